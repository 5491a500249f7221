#pragma once
/// \file
/// The Model of one PROB problem: everything the problem definition data sets (User's Manual
/// section 6) say, resolved and checked by the builder (builder.h), immutable afterwards.
///
/// The model is unit-free: every value is in the deck's own units (F force, L length, T time),
/// except the angular coordinates of angle nodes, which are always radians (DFLAG = "DEGREE"
/// input is converted). Deck numbering is kept: node and element numbers 1..NN and 1..NE map
/// to 0-based indices (NodeId::index()). Every other reference inside the model (an element's
/// material, a body location's body, ...) is a 0-based index into the matching vector, named
/// `*_index` or documented as such. Table numbers (MATE, BODY, LIMI, FLOW, TFUN) are arbitrary
/// positive integers chosen by the user; the tables are sorted by number and looked up with
/// the Find*() functions.
///
/// The changing quantities (positions, velocities, unstretched lengths, tensions, fixity) live
/// in State (state.h); the Model holds their initial values as the deck gave them.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/common/codes.h"
#include "seadyn/physics/catenary.h"
#include "seadyn/physics/material_law.h"
#include "seadyn/physics/ship_load_table.h"
#include "seadyn/physics/time_function.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::model {

/// A deck number (1-based) of a node or an element, distinct from 0-based indices.
/// `number == 0` means "none".
template <typename Tag>
struct Id {
  int number = 0;

  constexpr int index() const { return number - 1; }
  constexpr bool valid() const { return number > 0; }
  static constexpr Id FromIndex(int index) { return Id{index + 1}; }

  friend constexpr bool operator==(Id a, Id b) { return a.number == b.number; }
  friend constexpr bool operator!=(Id a, Id b) { return a.number != b.number; }
  friend constexpr bool operator<(Id a, Id b) { return a.number < b.number; }
};
using NodeId = Id<struct NodeTag>;
using ElementId = Id<struct ElementTag>;

// ---------------------------------------------------------------------------------------------
// Problem flags (PROB record, section 6.3)

/// Gravity from IDIR and GRAV (section 6.3 note 1: IDIR = -2 means gravity acts in -Y).
struct Gravity {
  int axis = -1;              ///< 0 (X), 1 (Y), 2 (Z); -1 when IDIR = 0 (no gravity)
  int sign = 0;               ///< +1 or -1: gravity acts in the +axis or -axis direction
  double acceleration = 0.0;  ///< GRAV (L T^-2); 32.17 when IDIR != 0 and GRAV is not given

  bool active() const { return axis >= 0; }
  /// Unit vector in the direction gravity acts (zero without gravity).
  Eigen::Vector3d direction() const;
  /// Unit vector pointing up (against gravity; zero without gravity).
  Eigen::Vector3d up() const { return -direction(); }
  /// The vertical coordinate of `p`, increasing upwards (0 without gravity).
  double Height(const Eigen::Vector3d& p) const { return axis < 0 ? 0.0 : -sign * p[axis]; }
};

using InputEcho = common::InputEcho;

struct ProblemFlags {
  int node_count = 0;     ///< NN
  int element_count = 0;  ///< NE
  Gravity gravity;        ///< IDIR, GRAV
  /// JDYN >= 0: mass and acceleration terms available; false for JDYN = -1 (DYN, MODE and FREQ
  /// not allowed).
  bool dynamics = true;
  InputEcho echo = InputEcho::kEcho;  ///< IPRO
  /// INDRAG != 0: components asking for a user drag model (IDRG, IDRB != 0) get it; false:
  /// the built-in coefficients of appendix C everywhere.
  bool user_drag = false;
  int user_drag_flag = 0;  ///< INDRAG as written (the DRAG expressions' INDRAG variable)
  /// NSFILE: 0 no ship load data; > 0 that many ships in this run's fixed-format block;
  /// < 0 a ship load file with |NSFILE| ships.
  int ship_file = 0;
};

// ---------------------------------------------------------------------------------------------
// Nodes

/// Per-component constraint code (NODE words 6-8, section 6.14 note 2).
enum class Constraint : std::uint8_t {
  kFree,            ///< 0: free
  kFixed,           ///< 1: fixed, may be released by a limit condition
  kPayoutReserved,  ///< 2: fixed, reserved for payout; free when activated; no limit release
  kFixedNoRelease,  ///< 3: fixed, cannot be freed by a limit condition
  kSlave,           ///< N > 3: the node is slaved to node N (Node::master)
};

/// What a node is in the master/slave structure (section 6.14 notes 1, 3, 8).
enum class NodeRole : std::uint8_t {
  kPoint,         ///< an ordinary three-component node
  kBodyPosition,  ///< first node of a rigid body pair (ship or mooring buoy): its position; master
  kBodyAngle,     ///< second node of a rigid body pair: its three angles (radians)
  kSlave,         ///< rigidly attached to a master (numbered after every non-slave node)
};

/// How a node got its (final) definition, for the listing.
enum class NodeOrigin : std::uint8_t {
  kNodeRecord,      ///< given on a NODE record (`record` is that NODE record)
  kNodeGeneration,  ///< generated by NODE KSKP (`record` is the NODE record with KSKP != 0)
  kLineGeneration,  ///< generated by a LINE record (`record` is that LINE record)
};

struct NodeSource {
  NodeOrigin origin = NodeOrigin::kNodeRecord;
  common::RecordRef record;  ///< the defining record (last definition wins, 6.14 note 5)
};

struct Node {
  /// Initial position (L). For an angle node: its three angular coordinates (radians).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  NodeId id;
  NodeId master;  ///< for a slave: its master (the body's position node); else none
  std::array<Constraint, 3> constraints{Constraint::kFree, Constraint::kFree, Constraint::kFree};
  NodeRole role = NodeRole::kPoint;
  NodeSource source;
};

/// A rigid body (ship or mooring buoy): a master node pair and its slaves (section 3, 6.14).
enum class RigidBodyKind { kShip, kMooringBuoy };

struct RigidBody {
  RigidBodyKind kind = RigidBodyKind::kMooringBuoy;
  NodeId position_node;          ///< the master (location node)
  NodeId angle_node;             ///< position_node + 1
  std::vector<NodeId> slaves;    ///< in numerical order (the first two are the buoy's reference)
  int ship_index = -1;           ///< into Model::ships (ships)
  int body_location_index = -1;  ///< into Model::body_locations (mooring buoys)
};

// ---------------------------------------------------------------------------------------------
// Elements and materials

using ElementKind = common::ElementKind;    ///< KOMP: tension-only, compression, catenary
using InitialState = common::InitialState;  ///< ISIGO

struct ElementSource {
  int record_index = 0;    ///< into ProblemDefinition::elem: the record that gave or generated it
  bool generated = false;  ///< generated (section 6.6 note 1) by the record before a gap
};

struct Element {
  double initial_tension = 0.0;  ///< SIG or the TENS value (F), per ISIGO (see builder.cc)
  /// ISIGO 1 and 2: SIG or the TENS value as given, the dummy tension of 6.6 note 2 (F); 0 for
  /// ISIGO 0. (ISIGO 2 computes initial_tension from DSO, so the dummy is kept apart.)
  double dummy_tension = 0.0;
  double unstretched_length = 0.0;  ///< l0 (L), per ISIGO
  double initial_length = 0.0;      ///< distance between the initial node positions (L)
  ElementId id;
  std::array<NodeId, 2> nodes;
  int material_index = 0;  ///< into Model::materials
  ElementKind kind = ElementKind::kTensionOnly;
  /// MEDIUM: 0-based fluid index (MEDIUM 1 = 0). Always < fluids.size() when Model::fluids is
  /// not empty; with no fluids (no FLUI records, or IDIR = 0) it is 0 and means "no fluid".
  int fluid_index = 0;
  int catenary_line = 0;  ///< N when DSO = -N (LINE catenary N), else 0
  ElementSource source;
};

/// MATE (section 6.13).
struct Material {
  explicit Material(physics::MaterialLaw material_law) : law(material_law) {}

  int number = 0;
  int drag_code = 0;      ///< IDRG: 0 built-in drag; != 0 user drag model when INDRAG != 0
  double diameter = 0.0;  ///< DIAM (L)
  double weight = 0.0;    ///< G3: weight per unit unstretched length in its medium (F/L)
  int fluid_index = 0;    ///< MED: reference medium of G3, 0-based (as Element::fluid_index)
  double added_mass_coefficient = 1.0;  ///< CAMC
  double ultimate_tension = 0.0;        ///< TENULT (F), FREQ only
  physics::MaterialLaw law;             ///< the tension-strain law, with damping CA1/EA1
  int record_index = 0;                 ///< into ProblemDefinition::mate
};

// ---------------------------------------------------------------------------------------------
// Fluids, bodies, limits

/// FLUI (section 6.8). Fluid 0 is the lowest; it extends infinitely below its surface. The
/// last fluid extends infinitely upwards.
struct Fluid {
  double surface = 0.0;          ///< FDEPTH: coordinate of the surface along the gravity axis (L)
  bool surface_given = false;    ///< false for the highest fluid when FDEPTH is not given
  double viscosity = 0.0;        ///< kinematic viscosity (L^2/T); codes 1, 2 are ft^2/s values
  double specific_weight = 0.0;  ///< (F/L^3); codes 1, 2 are lb/ft^3 values
  common::FluidProperties properties = common::FluidProperties::kGiven;
  int record_index = 0;
};

/// BODY (section 6.5), defaults applied.
struct Body {
  int number = 0;
  int drag_code = 0;                    ///< IDRB
  double buoyancy = 0.0;                ///< ADM (F); negative is weight
  double diameter = 0.0;                ///< DBU (L)
  double length = 0.0;                  ///< BLEN (L): 0 sphere or lump, > 0 in-line cylinder
  double added_mass_coefficient = 0.5;  ///< BAMC (0.5 sphere, 1.0 cylinder by default)
  double wind_drag = 0.0;               ///< BWND (L^2)
  double current_drag = 0.0;            ///< BSCD (L^2)
  double moment_of_inertia = 0.0;       ///< BMOM (F L T^2)
  int fluid_index = 0;                  ///< MEDMB, 0-based (as Element::fluid_index)
  int record_index = 0;

  bool cylinder() const { return length > 0.0; }
};

/// One body placed at one node (BLOC, section 6.4).
struct BodyLocation {
  int body_index = 0;  ///< into Model::bodies
  NodeId node;
  bool mooring_buoy = false;  ///< at a master node: a rigid body (RigidBody)
  int record_index = 0;       ///< into ProblemDefinition::bloc
};

using LimitKind = common::LimitKind;

/// LIMI (section 6.10).
struct LimitSet {
  int number = 0;
  double coordinate = 0.0;        ///< CORDLM: vertical coordinate of the limit (L)
  double tolerance = 0.0;         ///< TOLIM (L)
  double release_factor = 1.001;  ///< RELFAC (DYN only; 1.0 in statics)
  LimitKind kind = LimitKind::kSurface;
  int record_index = 0;
  /// Our elastic, frictional seabed (LIMI words 6 to 9; deck::LimiRecord): KBOT (F/L³), CBOT
  /// (F·T/L³), FRIC (μ) and VFRIC (L/T). KBOT = 0: the manual's rigid limit.
  double seabed_stiffness = 0.0;
  double seabed_damping = 0.0;
  double friction = 0.0;
  double friction_velocity = 0.0;
  bool elastic() const { return seabed_stiffness > 0.0; }
};

/// Where a limit location came from.
enum class LimitSource {
  kLloc,    ///< LLOC record (section 6.12)
  kBloc,    ///< BLOC word 5 (section 6.4)
  kLimcat,  ///< LINE LIMCAT: a generated node on the bottom (section 6.11 note 3)
};

struct LimitLocation {
  NodeId node;
  int limit_index = 0;  ///< into Model::limits
  LimitSource source = LimitSource::kLloc;
  int record_index = 0;  ///< into the vector of its source data set
};

// ---------------------------------------------------------------------------------------------
// Libraries and the rest

/// FLOW (section 6.7).
struct FlowField {
  int number = 0;
  int code = 0;  ///< 1 uniform velocity (parameters 0-2 = X, Y, Z components); < 0 user |code|
  std::array<double, 10> parameters{};
  int record_index = 0;
};

/// TFUN (section 6.18): physics::TimeFunction.
using TimeFunction = physics::TimeFunction;

/// SHIP (section 6.15), defaults applied.
struct Ship {
  NodeId node;          ///< ISHIP: the ship's position node (its angle node is node + 1)
  int load_source = 0;  ///< LSHP: -1 search file, 0 analytical, n > 0 n-th ship of the file
  double propeller_coefficient = 1.0;
  double resistance_coefficient = 0.0;  ///< CR; 0 = computed (note 5)
  double wetted_surface_coefficient = 2.70;
  double midship_coefficient = 0.98;
  double length = 0.0;
  double end_wind_area = 0.0;
  double side_wind_area = 0.0;
  double waterline_length = 0.0;
  double beam = 0.0;
  double draft = 0.0;
  double displacement = 0.0;
  double propeller_area = 0.0;
  double wind_force_factor = 1.0;
  double current_force_factor = 1.0;
  double length_factor = 1.0;
  double velocity_factor = 1.0;
  std::array<double, 4> restoring{1e22, 1e22, 1e22, 0.0};
  /// WDEPTH (L): given, or 10 x the draft (SDRFT, or the load file ship's TSD when the ship
  /// loads are in this run). 0 when unknown (external load file, no draft given).
  double water_depth = 0.0;
  bool scaled = false;  ///< LSHP != 0 with the dimensions (words 7-14) given: similarity scaling
  /// SHIP word 24 (extension): L̄90 of G-12; NaN when not given.
  double beam_flow_centre = std::numeric_limits<double>::quiet_NaN();
  /// SHIP word 25 (extension): f_h of F-10 to F-12; NaN when not given.
  double depth_factor = std::numeric_limits<double>::quiet_NaN();
  /// LSHP != 0: the ship of Model::ship_load_tables its loads come from (LSHP − 1, or the
  /// equivalent ship LSHP = −1 found); −1 when the load data are not in this run (NSFILE < 0).
  int load_table = -1;
  /// That table scaled to this ship (appendix F), in FLUI record 1's water; none when there is
  /// no table or no water.
  std::optional<physics::ShipLoadTableModel> load_model;
  /// SHIP words 26-28 (extension): the moments of inertia about local axes 1, 2, 3 (roll,
  /// pitch, yaw; F L T²), for MODE; 0 when not given.
  std::array<double, 3> inertia{0.0, 0.0, 0.0};
  int record_index = 0;

  /// What the load functions need (words 3-14 and 23).
  physics::ShipParticulars particulars() const;
};

/// STRU (section 6.16).
struct StrumString {
  std::vector<ElementId> elements;  ///< in sequence along the string
  int record_index = 0;
};

/// INVE (section 6.9).
struct InventoryFactors {
  double force_factor = 1.0;
  double buoy_length_factor = 1.0;
  double line_diameter_factor = 1.0;
  bool print_inventory = false;
};

/// A catenary of a LINE record with NCAT != 0 (section 6.11), numbered 1, 2, ... in input
/// order: referred to by TENS LCODE = N and ELEM DSO = -N. It lies in the vertical plane
/// through its two reference nodes (positions as they were when the LINE record was read).
struct LineCatenary {
  explicit LineCatenary(physics::CatenaryLayout catenary_layout) : layout(catenary_layout) {}

  int number = 0;
  NodeId low_node;   ///< NOLD (plane origin)
  NodeId high_node;  ///< I
  physics::CatenaryLayout layout;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< position of NOLD (L)
  Eigen::Vector3d horizontal = Eigen::Vector3d::Zero();  ///< unit x of the plane, NOLD -> I
  Eigen::Vector3d up = Eigen::Vector3d::Zero();          ///< unit y of the plane (against gravity)
  int limit_index = -1;  ///< LIMCAT, into Model::limits; -1 when not given
  int record_index = 0;  ///< into ProblemDefinition::line
  int order_index = 0;   ///< position of the LINE record in ProblemDefinition::order

  /// The plane's horizontal coordinate of a 3-D point.
  double PlaneX(const Eigen::Vector3d& p) const { return (p - origin).dot(horizontal); }
  /// The plane's vertical coordinate of a 3-D point.
  double PlaneY(const Eigen::Vector3d& p) const { return (p - origin).dot(up); }
  /// The 3-D point of plane coordinates (x, y).
  Eigen::Vector3d ToSpace(double x, double y) const { return origin + x * horizontal + y * up; }
};

// ---------------------------------------------------------------------------------------------

/// The model of one PROB problem. Built once by BuildModel (builder.h), then const.
struct Model {
  ProblemFlags flags;
  std::vector<Node> nodes;          ///< NN, index = number - 1
  std::vector<Element> elements;    ///< NE, index = number - 1
  std::vector<Material> materials;  ///< sorted by number
  /// At most two; empty when there is no FLUI record or IDIR = 0 (fluids are used only with
  /// gravity, section 6.8): then nothing has buoyancy or fluid loads.
  std::vector<Fluid> fluids;
  std::vector<Body> bodies;                    ///< sorted by number
  std::vector<BodyLocation> body_locations;    ///< BLOC input order
  std::vector<LimitSet> limits;                ///< sorted by number
  std::vector<LimitLocation> limit_locations;  ///< LINE LIMCAT, then BLOC, then LLOC order
  std::vector<FlowField> flows;                ///< sorted by number
  std::vector<TimeFunction> time_functions;    ///< sorted by number
  std::vector<Ship> ships;                     ///< SHIP input order ("ship number" = index + 1)
  /// The ship load data of the run's fixed-format block (appendix B, NSFILE > 0).
  std::vector<physics::ShipLoadTableData> ship_load_tables;
  std::vector<RigidBody> rigid_bodies;     ///< sorted by position node
  std::vector<StrumString> strum_strings;  ///< STRU input order
  /// The compiled user models (DRAG, TFNU, CURU data sets); never null after building.
  std::shared_ptr<const physics::UserModels> user_models;
  std::optional<InventoryFactors> inventory;  ///< INVE given (inventory used only then)
  std::vector<LineCatenary> catenaries;       ///< catenary N at index N - 1
  InitialState initial_state = InitialState::kEquilibrium;  ///< ISIGO of the first ELEM record
  int slave_count = 0;  ///< NSLAVE: slaves are nodes NN-NSLAVE+1 .. NN

  int node_count() const { return static_cast<int>(nodes.size()); }
  int element_count() const { return static_cast<int>(elements.size()); }
  /// NN - NSLAVE: the nodes that carry degrees of freedom.
  int active_node_count() const { return node_count() - slave_count; }

  const Node& node(NodeId id) const { return nodes[id.index()]; }
  const Element& element(ElementId id) const { return elements[id.index()]; }
  const Material& material_of(const Element& e) const { return materials[e.material_index]; }

  /// Index of table number `number`, or -1 when it is not defined.
  int FindMaterial(int number) const;
  int FindBody(int number) const;
  int FindLimit(int number) const;
  int FindFlow(int number) const;
  int FindTimeFunction(int number) const;
  /// Index into ships of the ship at `node`, or -1.
  int FindShip(NodeId node) const;
  /// Index into rigid_bodies of the body whose position node is `node`, or -1.
  int FindRigidBody(NodeId node) const;
};

}  // namespace seadyn::model
