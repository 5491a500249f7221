#pragma once
/// \file
/// What acts on the bodies at the surface in the statics: the SURF current and the WIND
/// (7.1.16, 7.1.18) on the ships, through their load functions (appendix G built-in, or the
/// load tables of appendixes B and F), and on the buoys held at a surface limit, through
/// BODY's BSCD and BWND; and the ships' restoring in heave, roll and pitch (SHIP words 19-22).
///
/// Headings (doc/readings.md): a flow's heading h (degrees) turns about the up axis by the
/// right-hand rule from the first global axis perpendicular to gravity, e_a: the flow goes
/// toward cos h·e_a + sin h·(up × e_a). A ship's bow points along R(θ)·e_a, its local axes are
/// 1 = R(θ)·(−e_a) aft, 3 = R(θ)·up and 2 = 3 × 1 starboard; its loads act at its reference
/// point (the force on its position node, the yaw moment M about axis 3 as the generalised
/// force J(θ)ᵀ·M on its angles).
///
/// The loads follow the ship's heading; their derivative with respect to the ship's angles is
/// not symmetric: LoadJacobian gives it for solve/heading_load_tangent.h. The restoring's
/// stiffness is symmetric and goes into the tangent.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/physics/ship_load_table.h"
#include "seadyn/physics/ship_loads_builtin.h"
#include "seadyn/physics/ship_particulars.h"
#include "seadyn/solve/rigid_bodies.h"

namespace seadyn::solve {

/// The headings of the surface current and the wind (degrees, global).
struct SurfaceHeadings {
  double current = 0.0;
  double wind = 0.0;
};

class SurfaceLoads {
 public:
  /// The ships, surface buoys and flows of the subanalysis `sub`. Errors (in the manual's
  /// style, each naming the record) go to `errors`; false when there are any.
  bool Setup(const model::Model& m, const model::Subanalysis& sub, const RigidBodies& rigid,
             std::vector<std::string>* errors);

  /// True when there is nothing to apply (no SURF, WIND or restoring).
  bool empty() const { return ships_.empty() && buoys_.empty(); }
  /// A SURF or WIND record is in the subanalysis.
  bool has_flow() const { return current_.speed != 0.0 || wind_.speed != 0.0; }
  /// The SAO's starting headings (SURF CAD, WIND WAD).
  SurfaceHeadings start_headings() const { return {current_.heading, wind_.heading}; }
  const SurfaceHeadings& headings() const { return headings_; }
  void set_headings(const SurfaceHeadings& h) { headings_ = h; }
  /// The headings after the heading sweep has turned by `turn` degrees (a flow turns only
  /// when its KODEC(2)/KODEW(2) is 1).
  SurfaceHeadings TurnedBy(double turn) const;
  /// KODEC(1), KODEW(1): how the current's and the wind's loads vary over the load steps.
  model::Ramp current_ramp() const { return current_.ramp; }
  model::Ramp wind_ramp() const { return wind_.ramp; }

  /// Adds the loads at the current and wind load factors and the restoring to `r` (3NN), at
  /// positions `x` (slaves placed). `on_surface[n]`: node n is held at a surface limit. False
  /// with `*why` when a load table cannot give a load (the manual's message). No allocation.
  bool Add(double current_factor, double wind_factor, const Eigen::VectorXd& x,
           const std::vector<bool>& on_surface, Eigen::VectorXd* r, std::string* why) const;

  /// The restoring's stiffness, K = −∂R/∂x: calls add(row, col, value) for row ≥ col (full
  /// component numbers) at `x`.
  template <typename AddEntry>
  void AddRestoringStiffness(const Eigen::VectorXd& x, AddEntry&& add) const;

  /// The ships (in SHIP order): their position and angle nodes (0-based).
  int ship_count() const { return static_cast<int>(ships_.size()); }
  int ship_angle_node(int i) const { return ships_[static_cast<std::size_t>(i)].angle; }
  int ship_position_node(int i) const { return ships_[static_cast<std::size_t>(i)].position; }
  /// −∂(SURF and WIND loads)/∂θ of ship i at angles θ (central differences): rows 0-2 its
  /// force, rows 3-5 the generalised moment on its angles. (They do not depend on position.)
  Eigen::Matrix<double, 6, 3> LoadJacobian(int i, double current_factor, double wind_factor,
                                           const Eigen::Vector3d& theta) const;

  /// The node of every buoy that takes the surface loads at a surface limit (its CURR body
  /// drag is left out there).
  bool is_surface_buoy(int node) const {
    return node < static_cast<int>(surface_buoy_.size()) &&
           surface_buoy_[static_cast<std::size_t>(node)];
  }

  /// A ship's local axes at angles θ (columns 1 aft, 2 starboard, 3 up).
  Eigen::Matrix3d ShipAxes(const Eigen::Vector3d& theta) const;
  /// The global direction of heading h (degrees).
  Eigen::Vector3d Direction(double heading_deg) const;

 private:
  struct Flow {
    double speed = 0.0;
    double heading = 0.0;
    model::Ramp ramp = model::Ramp::kHold;
    bool turns = false;
    double density = 0.0;  // ρ of the fluid it moves (water, air)
  };
  struct Ship {
    int number = 0;  // 1-based, SHIP input order
    int position = 0;
    int angle = 0;
    physics::ShipParticulars particulars;
    physics::BuiltinCurrentData current;
    const physics::ShipLoadTableModel* table = nullptr;     // LSHP != 0: the model's (B and F)
    std::array<double, 4> restoring{0, 0, 0, 0};            // finite SHIPK (0 where held)
    double rest_height = 0.0;                               // the position's start height
    Eigen::Vector3d rest_angles = Eigen::Vector3d::Zero();  // the start angles
  };
  struct Buoy {
    int node = 0;
    double wind_area = 0.0;     // BWND
    double current_area = 0.0;  // BSCD
  };

  bool SetupShip(const model::Model& m, const RigidBodies::Body& body,
                 std::vector<std::string>* errors);
  /// Ship s's SURF and WIND force and the generalised force J(θ)ᵀ·M of its yaw moment.
  bool Loads(const Ship& s, const Eigen::Vector3d& theta, double current_factor, double wind_factor,
             Eigen::Vector3d* f, Eigen::Vector3d* q) const;
  /// The ship's loads in global components: force f and yaw moment about local 3 (`axes`).
  /// False (with `*why`) when a load table cannot give them.
  bool ShipLoad(const Ship& s, const Eigen::Matrix3d& axes, double current_factor,
                double wind_factor, Eigen::Vector3d* f, double* yaw, std::string* why) const;

  Flow current_;
  Flow wind_;
  SurfaceHeadings headings_;
  std::vector<Ship> ships_;
  std::vector<Buoy> buoys_;
  std::vector<bool> surface_buoy_;  // NN
  Eigen::Vector3d up_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d east_ = Eigen::Vector3d::Zero();   // e_a
  Eigen::Vector3d north_ = Eigen::Vector3d::Zero();  // up × e_a
  int vertical_ = -1;
};

template <typename AddEntry>
void SurfaceLoads::AddRestoringStiffness(const Eigen::VectorXd& x, AddEntry&& add) const {
  for (const Ship& s : ships_) {
    if (s.restoring[0] == 0.0 && s.restoring[1] == 0.0 && s.restoring[2] == 0.0) continue;
    const Eigen::Matrix3d axes = ShipAxes(x.segment<3>(3 * s.angle));
    // The horizontal roll and pitch axes at the ship's heading.
    Eigen::Vector3d aft = axes.col(0) - axes.col(0).dot(up_) * up_;
    if (aft.norm() > 0.0) aft.normalize();
    const Eigen::Vector3d starboard = up_.cross(aft);
    const int h = 3 * s.position + vertical_;
    if (s.restoring[0] != 0.0) add(h, h, s.restoring[0]);
    Eigen::Matrix3d k =
        s.restoring[1] * aft * aft.transpose() + s.restoring[2] * starboard * starboard.transpose();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j) {
        if (k(i, j) != 0.0) add(3 * s.angle + i, 3 * s.angle + j, k(i, j));
      }
      // Heave/pitch coupling (the angle node follows its position node: row > column).
      if (s.restoring[3] != 0.0 && starboard[i] != 0.0) {
        add(3 * s.angle + i, h, s.restoring[3] * starboard[i]);
      }
    }
  }
}

}  // namespace seadyn::solve
