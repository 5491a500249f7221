#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "builder_internal.h"
#include "seadyn/common/format.h"
#include "seadyn/common/large_memory.h"

namespace seadyn::model::builder_internal {

namespace {

Eigen::Vector3d ToVector(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Constraint ConstraintOf(int code) {
  switch (code) {
    case 0:
      return Constraint::kFree;
    case 1:
      return Constraint::kFixed;
    case 2:
      return Constraint::kPayoutReserved;
    case 3:
      return Constraint::kFixedNoRelease;
    default:
      return code > 3 ? Constraint::kSlave : Constraint::kFree;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Nodes: NODE and LINE records in input order (sections 6.11, 6.14)

void Builder::Nodes() {
  common::ReserveLarge(&model_.nodes,
                       static_cast<std::size_t>(nn_));  // huge pages (common/large_memory.h)
  model_.nodes.resize(static_cast<std::size_t>(nn_));
  for (int i = 0; i < nn_; ++i) model_.nodes[static_cast<std::size_t>(i)].id = NodeId::FromIndex(i);
  defined_.assign(static_cast<std::size_t>(nn_), 0);
  degrees_.assign(static_cast<std::size_t>(nn_), 0);
  int previous_node_record = -1;  // the NODE record input before the current one (note 5)
  for (std::size_t pos = 0; pos < def_.order.size(); ++pos) {
    const RecordRef& ref = def_.order[pos];
    if (ref.set == DataSet::kNode) {
      NodeRecord(ref.index, previous_node_record);
      previous_node_record = ref.index;
    } else if (ref.set == DataSet::kLine) {
      LineRecord(ref.index, static_cast<int>(pos));
    }
  }
}

// Constraint codes of a NODE record. Reading taken (section 6.14 note 2, "N - means the node
// is slaved to node N"): a code N > 3 slaves the whole node, so all three codes must name the
// same master; codes 1, 2 and 3 are constraints, so a master is node 4 or above.
bool Builder::ResolveCodes(const deck::NodeRecord& rec, bool report, Codes* out) {
  *out = Codes{};
  if (!rec.slave()) {
    for (int c = 0; c < 3; ++c) {
      out->constraints[static_cast<std::size_t>(c)] =
          ConstraintOf(rec.constraints[static_cast<std::size_t>(c)]);
    }
    return true;
  }
  const auto& k = rec.constraints;
  if (k[0] != k[1] || k[1] != k[2]) {
    if (report) {
      Err(rec, "NODE", 6, "NODFIX X",
          "a slave node names its master in all three constraint codes (section 6.14 note 2), "
          "found " +
              Num(k[0]) + ", " + Num(k[1]) + ", " + Num(k[2]));
    }
    return false;
  }
  const int master = k[0];
  if (master > nn_) {
    if (report) {
      Err(rec, "NODE", 6, "NODFIX X", deck::NotDeclared("master node " + Num(master), nn_, "node"));
    }
    return false;
  }
  if (master == rec.number) {
    if (report)
      Err(rec, "NODE", 6, "NODFIX X", "node " + Num(master) + " cannot be slaved to itself");
    return false;
  }
  out->constraints = {Constraint::kSlave, Constraint::kSlave, Constraint::kSlave};
  out->master = NodeId{master};
  return true;
}

void Builder::Define(int number, const Eigen::Vector3d& p, const Codes& codes, NodeOrigin origin,
                     RecordRef record) {
  const auto i = static_cast<std::size_t>(number - 1);
  Node& n = model_.nodes[i];
  n.position = p;
  n.constraints = codes.constraints;
  n.master = codes.master;
  n.source = {origin, record};
  defined_[i] = kDefined;
  degrees_[i] = 0;
}

void Builder::NodeRecord(int index, int previous) {
  const deck::NodeRecord& r = def_.node[static_cast<std::size_t>(index)];
  if (r.number <= 0) {
    failed_ = true;  // reported by the parser
    return;
  }
  if (r.number > nn_) {
    Err(r, "NODE", 1, "I", NodeOutOfRange(r.number));
    return;
  }
  Codes codes;
  if (!ResolveCodes(r, /*report=*/true, &codes)) codes = Codes{};
  Define(r.number, ToVector(r.position), codes, NodeOrigin::kNodeRecord, {DataSet::kNode, index});
  degrees_[static_cast<std::size_t>(r.number - 1)] = r.degrees ? 1 : 0;
  if (r.generation_increment > 0) NodeLine(index, previous);
}

// Section 6.14 note 5: KSKP != 0 makes this node the last of a straight line whose first node
// is the one input before it (the previous NODE record); the nodes between are generated
// evenly, numbers incremented by KSKP, with the first node's constraint codes.
void Builder::NodeLine(int index, int previous) {
  const deck::NodeRecord& last = def_.node[static_cast<std::size_t>(index)];
  const int k = last.generation_increment;
  if (previous < 0) {
    Err(last, "NODE", 2, "KSKP",
        "no NODE record comes before this one to start the line of generated nodes (section "
        "6.14 note 5)");
    return;
  }
  const deck::NodeRecord& first = def_.node[static_cast<std::size_t>(previous)];
  if (first.number <= 0 || first.number > nn_) {
    failed_ = true;  // reported with the first record
    return;
  }
  const int f = first.number;
  const int l = last.number;
  if (l <= f) {
    Err(last, "NODE", 2, "KSKP",
        "the generated line runs from node " + Num(f) + " (the NODE record before) to node " +
            Num(l) + ", which must have the higher number (section 6.14 note 5)");
    return;
  }
  if ((l - f) % k != 0) {
    Err(last, "NODE", 2, "KSKP",
        "the node numbers of the line ends " + Num(f) + " and " + Num(l) + " differ by " +
            Num(l - f) + ", not a multiple of KSKP = " + Num(k) + " (section 6.14 note 5)");
    Cover(f + 1, 1, l - f - 1);  // the nodes between are accounted for by this error
    return;
  }
  Codes codes;
  if (!ResolveCodes(first, /*report=*/false, &codes)) codes = Codes{};
  const Eigen::Vector3d p0 = ToVector(first.position);
  const Eigen::Vector3d p1 = ToVector(last.position);
  const int steps = (l - f) / k;
  if (!std::isfinite((p1 - p0).norm())) {
    Eigen::Index axis = 0;
    (p1 - p0).cwiseAbs().maxCoeff(&axis);
    static constexpr const char* kAxes[] = {"X", "Y", "Z"};
    Err(last, "NODE", 3 + static_cast<int>(axis), kAxes[axis],
        "cannot generate the nodes between the line ends: " + TooFarApart(f, l));
    Cover(f + k, k, steps - 1);
    return;
  }
  for (int j = 1; j < steps; ++j) {
    const double t = static_cast<double>(j) / steps;
    Define(f + j * k, p0 + t * (p1 - p0), codes, NodeOrigin::kNodeGeneration,
           {DataSet::kNode, index});
  }
}

void Builder::LineRecord(int index, int order_pos) {
  const deck::LineRecord& r = def_.line[static_cast<std::size_t>(index)];
  int number = 0;  // catenary number (1, 2, ... in input order), 0 for a straight line
  if (r.catenary()) {
    catenaries_.emplace_back();
    catenary_order_.push_back(order_pos);
    number = static_cast<int>(catenaries_.size());
  }
  if (r.start_node <= 0 || r.end_node <= 0) {
    failed_ = true;  // reported by the parser
    return;
  }
  const int nold = r.start_node;
  const int iend = r.end_node;
  const int k = r.increment;
  LineGeneration gen;
  gen.nfirst = r.first_node > 0 ? r.first_node : static_cast<long long>(nold) + k;
  const long long nfirst = gen.nfirst;
  if (r.count > 0) {
    const long long nlast = nfirst + static_cast<long long>(r.count - 1) * k;
    if (std::min(nfirst, nlast) < 1 || std::max(nfirst, nlast) > nn_) {
      Err(r, "LINE", r.first_node > 0 ? 6 : 1, r.first_node > 0 ? "NFIRST" : "NUMN",
          "the generated node numbers run from " + Num(nfirst) + " to " + Num(nlast) +
              " (NFIRST = " + Num(nfirst) + ", KSKP = " + Num(k) + ", NUMN = " + Num(r.count) +
              "), outside 1.." + Num(nn_) + " (PROB declares " + Plural(nn_, "node", "nodes") +
              ")");
      return;
    }
  }
  // From here on a failure leaves the nodes this record would generate "accounted for", so
  // that they are not also reported as omitted.
  const auto fail = [&] { Cover(nfirst, k, r.count); };
  if (!LineEndsDefined(r)) return fail();
  if (nold == iend && (r.count > 0 || r.catenary())) {
    Err(r, "LINE", 3, "I", "the line must end at a node other than NOLD = " + Num(nold));
    return fail();
  }
  // NBC (word 5): constraint codes of the generated nodes.
  if (r.copy != deck::BoundaryCopy::kNone) {
    const Node& from = model_.nodes[static_cast<std::size_t>(
        (r.copy == deck::BoundaryCopy::kFromStart ? nold : iend) - 1)];
    gen.codes.constraints = from.constraints;
    gen.codes.master = from.master;
  }
  gen.p0 = model_.nodes[static_cast<std::size_t>(nold - 1)].position;
  gen.p1 = model_.nodes[static_cast<std::size_t>(iend - 1)].position;
  gen.ref = RecordRef{DataSet::kLine, index};
  if ((r.count > 0 || r.catenary()) && !std::isfinite((gen.p1 - gen.p0).norm())) {
    Err(r, "LINE", 3, "I", "cannot generate nodes from NOLD to I: " + TooFarApart(nold, iend));
    return fail();
  }
  if (!r.catenary()) {
    StraightLine(r, gen);
    return;
  }
  if (!CatenaryLine(r, index, order_pos, number, gen)) fail();
}

bool Builder::LineEndsDefined(const deck::LineRecord& r) {
  bool ok = true;
  const int ends[2] = {r.start_node, r.end_node};
  for (int e = 0; e < 2; ++e) {
    const int n = ends[e];
    const int word = 2 + e;
    const char* name = e == 0 ? "NOLD" : "I";
    if (n > nn_) {
      Err(r, "LINE", word, name, NodeOutOfRange(n));
      ok = false;
    } else if (defined_[static_cast<std::size_t>(n - 1)] == kCovered) {
      failed_ = true;  // left undefined by an earlier failed generation (reported there)
      ok = false;
    } else if (defined_[static_cast<std::size_t>(n - 1)] == kUndefined) {
      Err(r, "LINE", word, name,
          "node " + Num(n) +
              " must be defined by a NODE or LINE record before this LINE record (section 6.11 "
              "note 1)");
      ok = false;
    }
  }
  return ok;
}

// NCAT = 0: NUMN nodes evenly spaced between NOLD and I (note 3).
void Builder::StraightLine(const deck::LineRecord& r, const LineGeneration& gen) {
  if (r.catenary_limit_set > 0) {
    Warn(r, "LINE", 10, "LIMCAT", "ignored: LIMCAT is used only with NCAT = 1");
  }
  const Eigen::Vector3d& p0 = gen.p0;
  const Eigen::Vector3d& p1 = gen.p1;
  for (int j = 0; j < r.count; ++j) {
    const double t = static_cast<double>(j + 1) / (r.count + 1);
    Define(static_cast<int>(gen.nfirst + static_cast<long long>(j) * r.increment),
           p0 + t * (p1 - p0), gen.codes, NodeOrigin::kLineGeneration, gen.ref);
  }
}

bool Builder::CatenaryParameters(const deck::LineRecord& r, int* limit_index) {
  const bool laid = r.shape != deck::LineShape::kCatenaryFree;
  bool params_ok = true;
  if (!(r.catenary_weight != 0.0)) {
    Err(r, "LINE", 8, "GCATW",
        "a catenary needs its weight per unit length (a weightless line is straight: NCAT = 0)");
    params_ok = false;
  } else if (laid && r.catenary_weight < 0.0) {
    Err(r, "LINE", 8, "GCATW",
        "a buoyant line (negative weight " + common::FormatG(r.catenary_weight, 10) +
            ") cannot be laid on the bottom (NCAT = " + Num(static_cast<int>(r.shape)) + ")");
    params_ok = false;
  }
  if (!(r.catenary_tension > 0.0)) {
    Err(r, "LINE", 9, "GCATH",
        "a catenary needs a positive horizontal tension component, found " +
            deck::DescribeWord(r.raw.Find(9)));
    params_ok = false;
  }
  *limit_index = -1;
  if (r.catenary_limit_set > 0) {
    if (r.shape == deck::LineShape::kCatenaryFree) {
      Warn(r, "LINE", 10, "LIMCAT", "ignored: LIMCAT is used only with NCAT = 1");
    } else {
      *limit_index = model_.FindLimit(r.catenary_limit_set);
      if (*limit_index < 0) {
        Err(r, "LINE", 10, "LIMCAT",
            "limit set " + Num(r.catenary_limit_set) + " is not defined by a LIMI record");
      }
    }
  }
  return params_ok;
}

// Catenary (NCAT = 1, 2, 3): in the vertical plane through NOLD and I (catenary.h).
bool Builder::CatenaryLine(const deck::LineRecord& r, int index, int order_pos, int number,
                           const LineGeneration& gen) {
  const int nold = r.start_node;
  const int iend = r.end_node;
  const Gravity& g = model_.flags.gravity;
  if (!g.active()) {
    Err(r, "LINE", 7, "NCAT", "catenary generation needs gravity (IDIR != 0 on the PROB record)");
    return false;
  }
  int limit_index = -1;
  if (!CatenaryParameters(r, &limit_index)) return false;
  const Eigen::Vector3d& p0 = gen.p0;
  const Eigen::Vector3d down = g.direction();
  const Eigen::Vector3d up = -down;
  const Eigen::Vector3d d = gen.p1 - p0;
  const double rise = d.dot(up);
  const Eigen::Vector3d horizontal = d - rise * up;
  const double span = horizontal.norm();
  if (rise < 0.0) {
    Err(r, "LINE", 2, "NOLD",
        "NOLD must be the lowest node of a catenary (section 6.11 word 2), but node " + Num(nold) +
            " is " + common::FormatG(-rise, 10) + " above node " + Num(iend));
    return false;
  }
  physics::CatenaryMode mode = physics::CatenaryMode::kFreeSag;
  if (r.shape == deck::LineShape::kCatenaryOnBottom) mode = physics::CatenaryMode::kLaidOnBottom;
  if (r.shape == deck::LineShape::kCatenaryNoBottomNodes) {
    mode = physics::CatenaryMode::kLaidNoBottomNodes;
  }
  std::string why;
  std::optional<physics::CatenaryLayout> layout = physics::CatenaryLayout::Create(
      mode, span, rise, r.catenary_weight, r.catenary_tension, &why);
  if (!layout) {
    Err(r, "LINE", 7, "NCAT",
        "cannot generate catenary " + Num(number) + " from node " + Num(nold) + " to node " +
            Num(iend) + ": " + why);
    return false;
  }
  // Reading of catenary.h: a laid line lies on the horizontal through NOLD (the manual's
  // default level). When LIMCAT names a limit at another level, say so.
  if (limit_index >= 0) {
    const LimitSet& ls = model_.limits[static_cast<std::size_t>(limit_index)];
    const double at = p0[g.axis];
    if (std::abs(at - ls.coordinate) > std::max(ls.tolerance, 1e-9 * (1.0 + std::abs(at)))) {
      Warn(r, "LINE", 10, "LIMCAT",
           "the line is laid on the level of NOLD (node " + Num(nold) + " at coordinate " +
               common::FormatG(at, 10) + "), not at the coordinate " +
               common::FormatG(ls.coordinate, 10) + " of limit set " + Num(ls.number));
    }
  }
  LineCatenary cat(*layout);
  cat.number = number;
  cat.low_node = NodeId{nold};
  cat.high_node = NodeId{iend};
  cat.origin = p0;
  cat.horizontal = span > 0.0 ? Eigen::Vector3d(horizontal / span) : Eigen::Vector3d::Zero();
  cat.up = up;
  cat.limit_index = limit_index;
  cat.record_index = index;
  cat.order_index = order_pos;
  const std::vector<physics::LineStation> stations = layout->Stations(r.count);
  for (std::size_t j = 0; j < stations.size() && static_cast<int>(j) < r.count; ++j) {
    const int n = static_cast<int>(gen.nfirst + static_cast<long long>(j) * r.increment);
    Define(n, cat.ToSpace(stations[j].x, stations[j].y), gen.codes, NodeOrigin::kLineGeneration,
           gen.ref);
    if (stations[j].on_bottom && limit_index >= 0) {
      model_.limit_locations.push_back({NodeId{n}, limit_index, LimitSource::kLimcat, index});
    }
  }
  catenaries_[static_cast<std::size_t>(number - 1)] = std::move(cat);
  return true;
}

void Builder::Cover(long long first, long long increment, int count) {
  generation_failed_ = true;
  for (int j = 0; j < count; ++j) {
    const long long n = first + j * increment;
    if (n < 1 || n > nn_) break;
    char& d = defined_[static_cast<std::size_t>(n - 1)];
    if (d == kUndefined) d = kCovered;
  }
}

// Section 6.14 note 6 and 10.1 "NODES OMITTED IN GENERATION" (SEADYN lists ones and zeros;
// we list the missing node numbers compactly).
void Builder::CheckNodesDefined() {
  std::vector<int> missing;
  for (int i = 0; i < nn_; ++i) {
    if (defined_[static_cast<std::size_t>(i)] == kUndefined) missing.push_back(i + 1);
  }
  nodes_complete_ = missing.empty() && !generation_failed_;
  if (missing.empty()) return;
  const bool one = missing.size() == 1;
  ProbErr(1, "NN",
          "NODES OMITTED IN GENERATION: " + CompactNumberList(missing, "node", "nodes") + " (" +
              Num(static_cast<long long>(missing.size())) + " of " + Num(nn_) + ") " +
              (one ? "is" : "are") + " not defined by NODE or LINE records (section 6.14 note 6)");
}

}  // namespace seadyn::model::builder_internal
