#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "builder_internal.h"
#include "seadyn/common/format.h"

namespace seadyn::model::builder_internal {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// The ship of a SHIP record (record `record_index`), its water depth still to be set.
Ship ShipOf(const deck::ShipRecord& r, int record_index) {
  Ship s;
  s.node = NodeId{r.node};
  s.load_source = r.load_source;
  s.propeller_coefficient = r.propeller_coefficient;
  s.resistance_coefficient = r.resistance_coefficient;
  s.wetted_surface_coefficient = r.wetted_surface_coefficient;
  s.midship_coefficient = r.midship_coefficient;
  s.length = r.length;
  s.end_wind_area = r.end_wind_area;
  s.side_wind_area = r.side_wind_area;
  s.waterline_length = r.waterline_length;
  s.beam = r.beam;
  s.draft = r.draft;
  s.displacement = r.displacement;
  s.propeller_area = r.propeller_area;
  s.wind_force_factor = r.wind_force_factor;
  s.current_force_factor = r.current_force_factor;
  s.length_factor = r.length_factor;
  s.velocity_factor = r.velocity_factor;
  s.restoring = r.restoring;
  if (r.beam_flow_centre_given) s.beam_flow_centre = r.beam_flow_centre;
  if (r.depth_factor_given) s.depth_factor = r.depth_factor;
  s.inertia = r.inertia;
  s.record_index = record_index;
  bool dimensions_given = false;
  for (int w = 7; w <= 14; ++w) {
    const deck::Word* word = r.raw.Find(w);
    if (word != nullptr && !word->empty() && word->number != 0.0) dimensions_given = true;
  }
  s.scaled = r.load_source != 0 && dimensions_given;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Masters, slaves, ships, bodies (sections 6.4, 6.5, 6.14, 6.15)

void Builder::Slaves() {
  slave_count_.assign(static_cast<std::size_t>(nn_), 0);
  int slaves = 0;
  int lowest_slave = 0;
  int highest_other = 0;
  first_slave_.assign(static_cast<std::size_t>(nn_), -1);
  for (int i = 0; i < nn_; ++i) {
    const Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (!n.master.valid()) {
      // (An undefined node was reported as omitted; it does not count here.)
      if (defined_[static_cast<std::size_t>(i)] == kDefined) highest_other = i + 1;
      continue;
    }
    ++slaves;
    if (lowest_slave == 0) lowest_slave = i + 1;
    const Node& m = model_.nodes[static_cast<std::size_t>(n.master.index())];
    if (m.master.valid()) {
      NodeErr(i, "node " + Num(i + 1) + " is slaved to node " + Num(n.master.number) +
                     ", which is itself a slave (of node " + Num(m.master.number) + ")");
      continue;
    }
    ++slave_count_[static_cast<std::size_t>(n.master.index())];
    int& first = first_slave_[static_cast<std::size_t>(n.master.index())];
    if (first < 0) first = i;
  }
  model_.slave_count = slaves;
  if (lowest_slave != 0 && lowest_slave < highest_other) {
    NodeErr(lowest_slave - 1,
            "slave node " + Num(lowest_slave) + " is numbered before node " + Num(highest_other) +
                ", which is not a slave: slave nodes must be numbered last (section 6.14 note 3)");
  }
}

namespace {

physics::ShipForceTable ForceTable(const deck::ShipLoadTable& t) {
  physics::ShipForceTable out;
  out.velocities = t.velocities;
  out.headings = t.headings;
  for (const std::vector<deck::ShipLoadCoefficients>& row : t.forces) {
    std::vector<physics::ShipLocalLoad> loads;
    for (const deck::ShipLoadCoefficients& c : row) {
      loads.push_back(physics::ShipLocalLoad{c.end_force, c.side_force, c.moment});
    }
    out.loads.push_back(std::move(loads));
  }
  return out;
}

physics::ShipLoadTableData TableData(const deck::ShipLoadData& d) {
  physics::ShipLoadTableData t;
  physics::ShipParticulars& p = t.particulars;
  p.length = d.length;
  p.end_wind_area = d.end_wind_area;
  p.side_wind_area = d.side_wind_area;
  p.waterline_length = d.waterline_length;
  p.beam = d.beam;
  p.draft = d.draft;
  p.displacement = d.displacement;
  p.propeller_area = d.propeller_area;
  t.wind_scale = d.wind_scale;
  t.test_depth = d.test_depth;
  t.wind = ForceTable(d.wind);
  t.current = ForceTable(d.current);
  return t;
}

}  // namespace

void Builder::Ships() {
  ship_at_.assign(static_cast<std::size_t>(nn_), -1);
  if (ship_loads_ != nullptr) {
    for (const deck::ShipLoadData& d : *ship_loads_)
      model_.ship_load_tables.push_back(TableData(d));
  }
  for (std::size_t i = 0; i < def_.ship.size(); ++i) {
    const deck::ShipRecord& r = def_.ship[i];
    if (!ShipNode(r)) continue;
    CheckShipLoadSource(r, static_cast<int>(i) + 1);
    Ship s = ShipOf(r, static_cast<int>(i));
    CheckShipDimensions(r);
    ShipWaterDepth(r, &s);
    ShipLoadTable(r, &s);
    ship_at_[static_cast<std::size_t>(r.node - 1)] = static_cast<int>(model_.ships.size());
    model_.ships.push_back(s);
  }
}

bool Builder::ShipNode(const deck::ShipRecord& r) {
  if (r.node <= 0) {
    failed_ = true;
    return false;
  }
  if (r.node > nn_) {
    Err(r, "SHIP", 1, "ISHIP", NodeOutOfRange(r.node));
    return false;
  }
  const Node& node = model_.nodes[static_cast<std::size_t>(r.node - 1)];
  if (node.master.valid()) {
    Err(r, "SHIP", 1, "ISHIP",
        "node " + Num(r.node) + " is a slave (of node " + Num(node.master.number) +
            ") and cannot be a ship's position node");
    return false;
  }
  if (ship_at_[static_cast<std::size_t>(r.node - 1)] >= 0) {
    const deck::ShipRecord& other = def_.ship[static_cast<std::size_t>(
        model_.ships[static_cast<std::size_t>(ship_at_[static_cast<std::size_t>(r.node - 1)])]
            .record_index)];
    Err(r, "SHIP", 1, "ISHIP",
        "a ship is already located at node " + Num(r.node) + " by " +
            deck::RecordLabel("SHIP", other.ordinal));
    return false;
  }
  if (r.node + 1 > nn_) {
    Err(r, "SHIP", 1, "ISHIP",
        "the ship at node " + Num(r.node) + " needs node " + Num(r.node + 1) +
            " for its angles (a rigid body is a node pair, section 6.14 note 1), but PROB "
            "declares " +
            Plural(nn_, "node", "nodes"));
  }
  return true;
}

// LSHP n: the n-th ship of the block; −1: the equivalent ship (nearest block coefficient).
void Builder::ShipLoadTable(const deck::ShipRecord& r, Ship* s) {
  const int n = static_cast<int>(model_.ship_load_tables.size());
  if (r.load_source > 0 && r.load_source <= n) {
    s->load_table = r.load_source - 1;
  } else if (r.load_source == -1 && n > 0) {
    std::string why;
    s->load_table = physics::FindEquivalentShip(model_.ship_load_tables, s->particulars(), &why);
    if (s->load_table < 0) Err(r, "SHIP", 2, "LSHP", why);
  }
  // The table scaled to the ship, checked here before anything runs (the solver evaluates it;
  // the water's density comes from FLUI record 1).
  const double g = model_.flags.gravity.acceleration;
  if (s->load_table < 0 || model_.fluids.empty() || !(g > 0.0)) return;
  std::optional<double> fh;
  if (std::isfinite(s->depth_factor)) fh = s->depth_factor;
  std::string why;
  s->load_model = physics::ShipLoadTableModel::Create(
      model_.ship_load_tables[static_cast<std::size_t>(s->load_table)], r.ordinal, s->particulars(),
      s->scaled ? physics::ShipScaling::kSimilarShip : physics::ShipScaling::kTableShip,
      physics::ShipTableFactors{s->wind_force_factor, s->current_force_factor, s->length_factor,
                                s->velocity_factor},
      model_.fluids.front().specific_weight / g, fh, &why);
  if (!s->load_model) {
    Err(r, "SHIP", 2, "LSHP", "the ship load data (appendix B) cannot be used: " + why);
  }
}

// 10.1 SHIP DATA INPUT ERROR: a ship (or ship scaling) from a load file that does not exist,
// or a ship number beyond those on the file.
void Builder::CheckShipLoadSource(const deck::ShipRecord& r, int ship_number) {
  const int nsfile = model_.flags.ship_file;
  const int on_file = nsfile < 0 ? -nsfile : nsfile;
  const std::string header = "SHIP DATA INPUT ERROR ON " + Num(ship_number) +
                             ": NO. OF SHIPS ON FILE = " + Num(on_file) +
                             ", LOAD FUNCTION OPTION = " + Num(r.load_source);
  if (r.load_source != 0 && nsfile == 0) {
    Err(r, "SHIP", 2, "LSHP",
        header +
            " (the loads are to come from a ship load file, but NSFILE = 0 on the PROB "
            "record gives none)");
  } else if (r.load_source > on_file && nsfile != 0) {
    Err(r, "SHIP", 2, "LSHP",
        header + " (the ship load file has no ship " + Num(r.load_source) + ")");
  }
}

// Analytical load functions (appendix G) and the search for an equivalent ship use the moored
// ship's own dimensions: they must be given (not silently zero).
void Builder::CheckShipDimensions(const deck::ShipRecord& r) {
  if (r.load_source > 0) return;
  const char* use = r.load_source == 0 ? "analytical load functions (LSHP = 0, appendix G) need"
                                       : "the search for an equivalent ship (LSHP = -1) needs";
  const struct {
    int word;
    const char* name;
    double value;
    const char* what;
  } needed[] = {{7, "SLT", r.length, "total length"},
                {10, "SLWL", r.waterline_length, "waterline length"},
                {11, "SBEAM", r.beam, "beam"},
                {12, "SDRFT", r.draft, "draft"},
                {13, "SDSP", r.displacement, "volume displacement"}};
  for (const auto& n : needed) {
    if (!(n.value > 0.0)) {
      Err(r, "SHIP", n.word, n.name, std::string(use) + " the ship's " + n.what);
    }
  }
  if (r.load_source != 0) return;
  // Appendix G's numbers the manual does not reproduce (doc/readings.md): inputs instead.
  if (!(r.resistance_coefficient > 0.0)) {
    Err(r, "SHIP", 4, "CR",
        "analytical load functions (LSHP = 0) need CR = C_r + dC_f (note 5): the residuary "
        "coefficient comes from Altman's Figure 38 (appendix G), which the manual does not "
        "reproduce");
  }
  if (!r.beam_flow_centre_given) {
    Err(r, "SHIP", 24, "L90",
        "analytical load functions (LSHP = 0) need L90, the beam-flow centre of pressure "
        "forward of midships over the length (G-12; 0.056 for the DD-692, -0.138 for the "
        "EC-2): the manual interpolates it by block coefficients it does not give");
  }
}

void Builder::ShipWaterDepth(const deck::ShipRecord& r, Ship* s) {
  // The draft: given, or the load file ship's (converted by FSLEN, note 3).
  double draft = r.draft;
  if (!(draft > 0.0) && r.load_source > 0 && ship_loads_ != nullptr &&
      r.load_source <= static_cast<int>(ship_loads_->size())) {
    draft = (*ship_loads_)[static_cast<std::size_t>(r.load_source - 1)].draft * r.length_factor;
  }
  if (r.water_depth_given) {
    s->water_depth = r.water_depth;
    // The depth correction of appendix G (G-5) divides by (h/H)^2 - 1: it needs h > H.
    if (draft > 0.0 && draft >= r.water_depth) {
      Err(r, "SHIP", 23, "WDEPTH",
          "DEPTH CORRECTION ERROR -- SHIP DRAFT EXCEEDS WATER DEPTH: the draft " +
              common::FormatG(draft, 10) + " is not less than the water depth " +
              common::FormatG(r.water_depth, 10));
    }
  } else {
    s->water_depth = 10.0 * draft;  // note 6 default (0 when the draft is unknown)
  }
}

void Builder::BodyLocations() {
  buoy_at_.assign(static_cast<std::size_t>(nn_), -1);
  const bool gravity = model_.flags.gravity.active();
  for (std::size_t i = 0; i < def_.bloc.size(); ++i) {
    const deck::BlocRecord& r = def_.bloc[i];
    if (r.body <= 0 || r.first_node <= 0 || r.last_node <= 0) {
      failed_ = true;
      continue;
    }
    const int body_index = model_.FindBody(r.body);
    if (body_index < 0) {
      Err(r, "BLOC", 1, "LBODN", "body " + Num(r.body) + " is not defined by a BODY record");
    }
    int limit_index = -1;
    if (r.limit_set > 0) {
      if (!gravity) {
        Err(r, "BLOC", 5, "LIMSET",
            "limits need gravity (IDIR != 0 on the PROB record, section 6.10)");
      } else {
        limit_index = model_.FindLimit(r.limit_set);
        if (limit_index < 0) {
          Err(r, "BLOC", 5, "LIMSET",
              "limit set " + Num(r.limit_set) + " is not defined by a LIMI record");
        }
      }
    }
    bool range_ok = true;
    if (r.first_node > nn_) {
      Err(r, "BLOC", 2, "LBEG", NodeOutOfRange(r.first_node));
      range_ok = false;
    }
    if (r.last_node > nn_ && r.last_node != r.first_node) {  // LEND defaults to LBEG
      Err(r, "BLOC", 3, "LEND", NodeOutOfRange(r.last_node));
      range_ok = false;
    }
    if (!range_ok) continue;
    const bool walked = ForRange(r.first_node, r.last_node, r.increment, [&](int n) {
      const auto ni = static_cast<std::size_t>(n - 1);
      if (n >= 2 && (slave_count_[ni - 1] > 0 || ship_at_[ni - 1] >= 0)) {
        Err(r, "BLOC", 2, "LBEG",
            "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
                ": a body cannot be located there");
        return;
      }
      if (body_index < 0) return;
      const Body& body = model_.bodies[static_cast<std::size_t>(body_index)];
      BodyLocation loc;
      loc.body_index = body_index;
      loc.node = NodeId{n};
      loc.record_index = static_cast<int>(i);
      if (slave_count_[ni] > 0) {
        // A body at a master node is a mooring buoy (a rigid body, section 6.4 note 2).
        if (ship_at_[ni] >= 0) {
          Err(r, "BLOC", 2, "LBEG",
              "node " + Num(n) +
                  " is a ship's position node and cannot also be a mooring buoy location");
          return;
        }
        if (buoy_at_[ni] >= 0) {
          const deck::BlocRecord& other = def_.bloc[static_cast<std::size_t>(
              model_.body_locations[static_cast<std::size_t>(buoy_at_[ni])].record_index)];
          Err(r, "BLOC", 2, "LBEG",
              "a mooring buoy is already located at node " + Num(n) + " by " +
                  deck::RecordLabel("BLOC", other.ordinal));
          return;
        }
        if (slave_count_[ni] < 2) {
          Err(r, "BLOC", 2, "LBEG",
              "IMPROPERLY DEFINED MOORING BUOY AT NODE " + Num(n) +
                  ": NO. OF SLAVES FOUND = " + Num(slave_count_[ni]) +
                  " (moorings require at least two slaves, section 6.4 note 2)");
        }
        if (body.cylinder()) {
          Err(r, "BLOC", 1, "LBODN",
              "body " + Num(body.number) +
                  " is cylindrical (BLEN = " + common::FormatG(body.length, 10) +
                  ") and cannot be the mooring buoy at node " + Num(n) + " (section 6.5 note 2)");
        }
        loc.mooring_buoy = true;
        buoy_at_[ni] = static_cast<int>(model_.body_locations.size());
      }
      model_.body_locations.push_back(loc);
      if (limit_index >= 0) {
        model_.limit_locations.push_back(
            {NodeId{n}, limit_index, LimitSource::kBloc, static_cast<int>(i)});
      }
    });
    if (!walked) {
      Err(r, "BLOC", 4, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_node) +
              " to LEND = " + Num(r.last_node));
    }
  }
}

void Builder::RigidBodies() {
  std::vector<int> body_of(static_cast<std::size_t>(nn_), -1);
  for (int i = 0; i < nn_; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool master = slave_count_[ui] > 0;
    if (!master && ship_at_[ui] < 0) continue;
    RigidBody b;
    if (ship_at_[ui] >= 0) {
      b.kind = RigidBodyKind::kShip;
      b.ship_index = ship_at_[ui];
    } else if (buoy_at_[ui] >= 0) {
      b.kind = RigidBodyKind::kMooringBuoy;
      b.body_location_index = buoy_at_[ui];
    } else {
      // Section 6.14 notes 1 and 8: a master is the position node of a ship or mooring buoy.
      const int first_slave = first_slave_[ui];
      if (first_slave >= 0) {
        NodeErr(first_slave, "node " + Num(first_slave + 1) + " is slaved to node " + Num(i + 1) +
                                 ", which is neither a ship (SHIP) nor a mooring buoy (BLOC): a "
                                 "master is the position node of a rigid body (section 6.14 "
                                 "notes 1, 8)");
      } else {
        failed_ = true;
      }
      continue;
    }
    b.position_node = NodeId::FromIndex(i);
    b.angle_node = NodeId::FromIndex(i + 1);
    if (i + 1 >= nn_) {
      if (b.kind == RigidBodyKind::kMooringBuoy) {
        const deck::BlocRecord& r = def_.bloc[static_cast<std::size_t>(
            model_.body_locations[static_cast<std::size_t>(b.body_location_index)].record_index)];
        Err(r, "BLOC", 2, "LBEG",
            "the mooring buoy at node " + Num(i + 1) + " needs node " + Num(i + 2) +
                " for its angles (a rigid body is a node pair, section 6.14 note 1), but PROB "
                "declares " +
                Plural(nn_, "node", "nodes"));
      } else {
        failed_ = true;  // reported with the SHIP record
      }
      continue;
    }
    const Node& angle = model_.nodes[ui + 1];
    if (angle.master.valid()) {
      NodeErr(i + 1, "node " + Num(i + 2) + " is the angle node of the rigid body at node " +
                         Num(i + 1) + " and cannot be a slave");
    }
    if (slave_count_[ui + 1] > 0 || ship_at_[ui + 1] >= 0) {
      NodeErr(i + 1, "node " + Num(i + 2) + " is the angle node of the rigid body at node " +
                         Num(i + 1) + " and cannot be the position node of another");
    }
    body_of[ui] = static_cast<int>(model_.rigid_bodies.size());
    model_.rigid_bodies.push_back(std::move(b));
  }
  for (int i = 0; i < nn_; ++i) {
    Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (!n.master.valid()) continue;
    n.role = NodeRole::kSlave;
    const int b = body_of[static_cast<std::size_t>(n.master.index())];
    if (b >= 0) model_.rigid_bodies[static_cast<std::size_t>(b)].slaves.push_back(n.id);
  }
  for (const RigidBody& b : model_.rigid_bodies) {
    model_.nodes[static_cast<std::size_t>(b.position_node.index())].role = NodeRole::kBodyPosition;
    model_.nodes[static_cast<std::size_t>(b.angle_node.index())].role = NodeRole::kBodyAngle;
  }
}

// DFLAG (section 6.14 word 9, note 1): angle nodes given in degrees are converted to radians.
void Builder::AngleNodes() {
  for (int i = 0; i < nn_; ++i) {
    if (!degrees_[static_cast<std::size_t>(i)]) continue;
    Node& n = model_.nodes[static_cast<std::size_t>(i)];
    if (n.role == NodeRole::kBodyAngle) {
      n.position *= kDegree;
    } else {
      Warn(def_.node[static_cast<std::size_t>(n.source.record.index)], "NODE", 9, "DFLAG",
           "ignored: DEGREE applies to angle nodes, and node " + Num(i + 1) +
               " is not the angle node of a ship or mooring buoy (section 6.14 note 1)");
    }
  }
}

void Builder::LimitLocations() {
  if (!model_.flags.gravity.active()) return;  // reported by Limits()
  for (std::size_t i = 0; i < def_.lloc.size(); ++i) {
    const deck::LlocRecord& r = def_.lloc[i];
    if (r.limit_set <= 0 || r.first_node <= 0 || r.last_node <= 0) {
      failed_ = true;
      continue;
    }
    const int limit_index = model_.FindLimit(r.limit_set);
    if (limit_index < 0) {
      Err(r, "LLOC", 1, "LIMSET",
          "limit set " + Num(r.limit_set) + " is not defined by a LIMI record");
    }
    bool range_ok = true;
    if (r.first_node > nn_) {
      Err(r, "LLOC", 2, "LBEG", NodeOutOfRange(r.first_node));
      range_ok = false;
    }
    if (r.last_node > nn_ && r.last_node != r.first_node) {  // LEND defaults to LBEG
      Err(r, "LLOC", 3, "LEND", NodeOutOfRange(r.last_node));
      range_ok = false;
    }
    if (!range_ok || limit_index < 0) continue;
    bool angle_reported = false;
    const bool walked = ForRange(r.first_node, r.last_node, r.increment, [&](int n) {
      if (model_.nodes[static_cast<std::size_t>(n - 1)].role == NodeRole::kBodyAngle) {
        if (!angle_reported) {
          Err(r, "LLOC", 2, "LBEG",
              "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
                  ": limits cannot be applied to it");
        }
        angle_reported = true;
        return;
      }
      model_.limit_locations.push_back(
          {NodeId{n}, limit_index, LimitSource::kLloc, static_cast<int>(i)});
    });
    if (!walked) {
      Err(r, "LLOC", 4, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_node) +
              " to LEND = " + Num(r.last_node));
    }
  }
}

}  // namespace seadyn::model::builder_internal
