#pragma once
/// \file
/// The CHEK subanalysis (User's Manual section 7.4): the adequacy of anchors, buoys and lines
/// in a state, against a capacity given on the request or looked up in the component
/// inventory of appendix D (inventory.h).
///
/// Per request, in deck order:
///  - Demand, from the state's element forces (the line forces acting ON the node, straight
///    elements T·(x_other − x_node)/l, catenary elements their end force of line_element.h, so
///    a catenary's part on the seabed is not carried by its bottom node; inactive elements
///    are not connected):
///      ANCH  the horizontal magnitude of the resultant line pull at the node; with a
///            negative ICODE (note 2, "the vertical load will be used") the magnitude of the
///            whole resultant, horizontal and vertical (reading);
///      BUOY  the net downward pull of the lines on the buoy (−F·up; lines on the buoy's
///            slave attachment nodes count for a mooring buoy's position node);
///      LINE  the element's tension in the state (a catenary element: its top tension).
///  - Capacity: CAPY when given (no bottom factor, used as given). Otherwise the inventory
///    entry whose identifier is CMPID (inventory units) times the INVE factor: ANCH holding
///    power (firm sand) × FRCVY × the bottom factor of JCODE (inventory.h, BottomFactors),
///    BUOY bar riser MAX. BUOYANCY × FRCVY (reading: the inventory's capacities are ultimate
///    values, as the anchors' holding power and the lines' strengths, and SAFAC gives the
///    margin), LINE chain or hawser strength × FRCVY.
///  - Verdict: adequate when capacity ≥ SAFAC × demand (SAFAC applies to a given CAPY as well:
///    reading, the conservative one). `ratio` = capacity/demand is the safety factor achieved.
///  - Anchors must be on the bottom: a node with a bottom limit (LIMI JANCR 1 or 3 at the
///    node) whose vertical component is not held in the state, or a node that is neither held
///    by a limit nor fixed in its vertical component, has lifted off or not reached the
///    bottom: "ANCHOR NOT ON BOTTOM AT NODE n", request skipped (section 10.2). Line counts
///    (7.4.2 note 5): at most 10 lines at a node with limits, 20 at a fixed node.
///
/// Messages (Summary::messages, section 10.2 words, the request named after them), e.g.
///   "ANCHOR NOT ON BOTTOM AT NODE 5; SKIP REQUEST FOR ANCH 5 (CHEK subanalysis, ANCH
///    record 1)"
///   "NO LINES CONNECTED TO NODE 7; SKIP REQUEST FOR BUOY 7 (CHEK subanalysis, BUOY record 2)"
///   "MORE THAN TWENTY LINES ON ANCHOR AT NODE 3; SKIP REQUEST FOR ANCH 3 (...)"
///   "CAPACITY AND COMPONENT ID BOTH ZERO; SKIP REQUEST FOR LINE 4 (...)"
///   "INVALID COMPONENT TYPE; SKIP REQUEST FOR LINE 4 (...): no CHAIN of size 0.8 in the
///    inventory"
/// plus this version's own, in the same form (each listed in check.cc's message table): no
/// INVE record (6.9 note 2: the inventory is used only with it), a bottom factor not known,
/// more than ten lines at a limited node, an element or node that does not exist, a check
/// that needs gravity (IDIR = 0), CONF and FREQ (FREQ is not supported yet: the present state
/// is checked). The same texts go to CheckContext::diags as warnings at the request's record.
/// Skipped requests are in `checks` with skipped = true. The SAO's status is kCompleted unless
/// the state does not fit the model (kFailed).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "seadyn/analysis/inventory.h"
#include "seadyn/deck/diagnostics.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/model/subanalysis.h"
#include "seadyn/solve/summary.h"

namespace seadyn::analysis {

/// What the session passes to CHEK besides the model, the SAO and the state.
struct CheckContext {
  /// Where the (S) messages also go, as warnings at each request's record; may be null.
  deck::Diagnostics* diags = nullptr;
  /// The type of the SAO before this CHEK in the problem (nullopt: none). FREQ (and a CONF
  /// record) gets the message that FREQ is not supported yet; the present state is checked.
  std::optional<model::SaoType> previous;
  /// The anchor bottom factors (JCODE); see inventory.h for the defaults and their sources.
  /// The SAO's BFAC records (model::ComponentChecks::bottom_factors, our extension) apply over:
  /// those for all three inventory types first, then those for one type, each in deck order.
  BottomFactors bottom_factors = DefaultBottomFactors();
  /// The inventory; null: StandardInventory(). Must outlive the call.
  const Inventory* inventory = nullptr;
};

/// One request's outcome. Forces in the problem's units (F), lengths L.
struct ComponentCheck {
  model::CheckKind kind = model::CheckKind::kAnchor;
  int id = 0;                               ///< NELD: node (ANCH, BUOY) or element (LINE)
  int code = 0;                             ///< ICODE as a component code (|ICODE| for anchors)
  std::string component;                    ///< ComponentName(), e.g. "NAVY STD STOCKLESS"
  bool vertical_load = false;               ///< ANCH with ICODE < 0
  std::optional<model::BottomType> bottom;  ///< JCODE (anchors)
  double bottom_factor = 1.0;  ///< applied to the inventory holding power (1 otherwise)
  /// Where bottom_factor came from (BottomFactors::source), for an inventory anchor; empty
  /// otherwise. E.g. "CHEK subanalysis, BFAC record 1 (line 14)".
  std::string bottom_factor_source;
  double component_id = 0.0;    ///< CMPID (inventory units), 0 when not given
  bool from_inventory = false;  ///< the capacity came from the inventory
  std::string stock_number;     ///< the inventory entry's federal stock number, if any
  /// The inventory entry's properties in the problem's units (0 when not from the inventory):
  /// anchor weight, buoy weight; line weight per unit length (F/L).
  double component_weight = 0.0;
  double weight_per_length = 0.0;
  double size = 0.0;  ///< chain size or hawser diameter × FDIVY; buoy O.D. × FLNVY (L)

  int lines = 0;  ///< active elements connected (ANCH, BUOY)
  /// ANCH, BUOY: the resultant of the line forces on the node (F); LINE: zero.
  Eigen::Vector3d line_force = Eigen::Vector3d::Zero();
  double horizontal = 0.0;  ///< |horizontal part of line_force| (F)
  double vertical = 0.0;    ///< line_force · up: upward pull positive (F)

  double demand = 0.0;         ///< F (see the file comment)
  double capacity = 0.0;       ///< F
  double safety_factor = 1.0;  ///< SAFAC, the factor required
  double allowable = 0.0;      ///< capacity / SAFAC (F)
  /// capacity / demand, the factor achieved; nullopt when the demand is 0.
  std::optional<double> ratio;
  bool adequate = false;
  bool skipped = false;  ///< not evaluated (see message)
  std::string message;   ///< why it was skipped, or a note (empty otherwise)
};

/// The CHEK subanalysis' result.
struct CheckResult {
  solve::Summary summary;              ///< kCompleted; every message in order
  std::vector<ComponentCheck> checks;  ///< one per request, in deck order
  /// InventoryListing(...) when the INVE print flag (word 4) is 1, else empty.
  std::string inventory_listing;
};

/// Runs the requests of the CHEK subanalysis `sub` on `state`. Never throws; a state whose
/// sizes do not match the model gives a failed Summary.
CheckResult RunChecks(const model::Model& model, const model::Subanalysis& sub,
                      const CheckContext& context, const model::State& state);

/// "ANCH", "BUOY", "LINE" (results.json's "kind").
std::string_view KindKeyword(model::CheckKind kind);

/// The readable table of the report: the title line "COMPONENT ADEQUACY CHECK", a heading
/// line with the columns TYPE, ID, COMPONENT, CMPID, LINES, DEMAND, CAPACITY, SAFAC, RATIO and
/// VERDICT, then one row per request in fixed-width columns (the exact layout is in
/// test/analysis/check_test.cc, ReportTable), e.g. the row
///   "ANCH       1  NAVY STD STOCKLESS           3000     1         3000        21000    1.5"
///   "        7  ADEQUATE" (one line).
/// VERDICT is ADEQUATE, INADEQUATE or SKIPPED; a row with a message (a skipped request, a
/// note) has it on the next line, indented by 6; an inventory anchor then has the line
///   "      BOTTOM FACTOR 0.33 FOR CODE 4 (SOFT MUD, LOOSE COARSE SAND, GRAVEL): <source>". Numbers
///   in %.6g style; "-" where nothing
/// applies. Ends with a newline. The inventory listing (CheckResult::inventory_listing) is
/// not part of it.
std::string CheckTable(const CheckResult& result);

}  // namespace seadyn::analysis
