#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "builder_internal.h"
#include "seadyn/common/format.h"
#include "seadyn/common/large_memory.h"

namespace seadyn::model::builder_internal {

// ---------------------------------------------------------------------------------------------
// Elements (section 6.6), TENS (6.17), the initial state (6.6 note 2)

namespace {

// Why an element cannot be attached to node n ("" when it can).
std::string AttachmentProblem(const Model& model, int n) {
  const Node& node = model.nodes[static_cast<std::size_t>(n - 1)];
  if (node.role == NodeRole::kBodyAngle) {
    return "node " + Num(n) + " is the angle node of the rigid body at node " + Num(n - 1) +
           " (its coordinates are angles): elements cannot be attached to it";
  }
  if (node.role == NodeRole::kBodyPosition) {
    return "node " + Num(n) +
           " is the position node of a rigid body: lines attach to ships and mooring buoys "
           "through slave nodes (section 6.14 note 8)";
  }
  return {};
}

}  // namespace

bool Builder::ElementFromRecord(const deck::ElemRecord& r, int record_index, Element* el) {
  bool ok = true;
  const int ends[2] = {r.first_node, r.second_node};
  for (int e = 0; e < 2; ++e) {
    const int n = ends[e];
    const int word = 2 + e;
    const char* name = e == 0 ? "IT1" : "IT2";
    if (n <= 0) {
      failed_ = true;  // reported by the parser
      ok = false;
    } else if (n > nn_) {
      Err(r, "ELEM", word, name, NodeOutOfRange(n));
      ok = false;
    } else {
      const std::string problem = AttachmentProblem(model_, n);
      if (!problem.empty()) {
        Err(r, "ELEM", word, name, problem);
        ok = false;
      }
    }
  }
  if (ok && r.first_node == r.second_node) {
    Err(r, "ELEM", 3, "IT2", "both ends of the element are node " + Num(r.first_node));
    ok = false;
  }
  int material_index = -1;
  if (r.material <= 0) {
    failed_ = true;
    ok = false;
  } else {
    material_index = model_.FindMaterial(r.material);
    if (material_index < 0) {
      Err(r, "ELEM", 5, "MAT", "material " + Num(r.material) + " is not defined by a MATE record");
      ok = false;
    }
  }
  int fluid_index = 0;
  std::string why;
  if (!FluidIndex(r.medium, &fluid_index, &why)) {
    Err(r, "ELEM", 11, "MEDIUM", why);
    ok = false;
  }
  // DSO: used with ISIGO = 2 and by catenary elements (note 4); -N names LINE catenary N.
  const bool uses_dso =
      model_.initial_state == InitialState::kGuessedDeformed || r.kind == ElementKind::kCatenary;
  const int ncat = static_cast<int>(catenaries_.size());
  if (r.catenary_line > 0 && uses_dso && r.catenary_line > ncat) {
    Err(r, "ELEM", 10, "DSO",
        "catenary " + Num(r.catenary_line) + " is not defined (the LINE records define " +
            Plural(ncat, "catenary", "catenaries") + ")");
    ok = false;
  }
  if (uses_dso && r.catenary_line == 0 && !(r.unstretched_length > 0.0)) {
    if (r.kind == ElementKind::kCatenary) {
      failed_ = true;  // the parser reported the missing DSO
    } else {
      Err(r, "ELEM", 10, "DSO",
          "ISIGO = 2 needs the unstretched length DSO (section 6.6 note 2), found " +
              deck::DescribeWord(r.raw.Find(10)));
    }
    ok = false;
  }
  if (!uses_dso && (r.catenary_line > 0 || r.unstretched_length != 0.0)) {
    Warn(r, "ELEM", 10, "DSO",
         "ignored: DSO is used only with ISIGO = 2 and by catenary elements (KOMP = -1)");
  }
  if (r.kind != ElementKind::kCompression && r.tension < 0.0) {
    Err(r, "ELEM", 9, "SIG",
        "an element that cannot support compression (KOMP = " + Num(static_cast<int>(r.kind)) +
            ") cannot have the initial tension " + common::FormatG(r.tension, 10));
    ok = false;
  }
  el->id = ElementId{r.number};
  el->nodes = {NodeId{r.first_node}, NodeId{r.second_node}};
  el->material_index = material_index;
  el->kind = r.kind;
  el->fluid_index = fluid_index;
  el->initial_tension = r.tension;
  el->unstretched_length = uses_dso ? r.unstretched_length : 0.0;
  el->catenary_line = uses_dso ? r.catenary_line : 0;
  el->source = {record_index, false};
  return ok;
}

// Section 6.6 note 1 (and 10.1 ELEMENT GENERATION ERROR): records in ascending element order,
// the first and the last (NE) given; the elements omitted between two records are generated
// from the one before the gap, node numbers incremented by the KSKP of the record after it,
// with the same properties.
void Builder::Elements() {
  const auto& recs = def_.elem;
  common::ReserveLarge(&model_.elements, static_cast<std::size_t>(ne_));  // huge pages
  model_.elements.resize(static_cast<std::size_t>(ne_));                  // id 0 until defined
  if (recs.empty()) {
    if (ne_ > 0) {
      ProbErr(2, "NE",
              "ELEMENT GENERATION ERROR: no ELEM record was input (PROB declares " +
                  Plural(ne_, "element", "elements") + ")");
    }
    return;
  }
  for (const deck::ElemRecord& r : recs) {
    if (r.number <= 0) {
      failed_ = true;  // the parser reported it; the numbering cannot be followed
      model_.elements.assign(static_cast<std::size_t>(ne_), Element{});
      return;
    }
  }
  // ISIGO is given on the first record only (word 8, note 2).
  model_.initial_state = recs.front().initial_state;
  int previous = 0;  // element number of the last accepted record
  bool previous_ok = false;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const deck::ElemRecord& r = recs[i];
    if (i > 0 && r.initial_state_given && r.initial_state != model_.initial_state) {
      Warn(r, "ELEM", 8, "ISIGO",
           "ignored: ISIGO is taken from the first ELEM record (section 6.6 word 8), which gives " +
               Num(static_cast<int>(model_.initial_state)));
    }
    if (r.number > ne_) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: element " + Num(r.number) + " is beyond the " +
              Plural(ne_, "element", "elements") + " PROB declares");
      continue;
    }
    if (i == 0 && r.number != 1) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: the first element was not input (the first ELEM record "
          "gives element " +
              Num(r.number) + ", section 6.6 note 1)");
    }
    if (r.number <= previous) {
      Err(r, "ELEM", 1, "I",
          "ELEMENT GENERATION ERROR: element cards are not in increasing element number order "
          "(element " +
              Num(r.number) + " follows element " + Num(previous) + ", section 6.6 note 1)");
      continue;
    }
    Element el;
    const bool ok = ElementFromRecord(r, static_cast<int>(i), &el);
    if (previous > 0 && r.number > previous + 1 && previous_ok) {
      const Element base = model_.elements[static_cast<std::size_t>(previous - 1)];
      const int k = r.node_increment;  // the parser made 0 or absent 1
      for (int e = previous + 1; e < r.number; ++e) {
        const long long d = static_cast<long long>(e - previous) * k;
        const long long n1 = base.nodes[0].number + d;
        const long long n2 = base.nodes[1].number + d;
        if (std::min(n1, n2) < 1 || std::max(n1, n2) > nn_) {
          Err(r, "ELEM", 7, "KSKP",
              "ELEMENT GENERATION ERROR: generated element " + Num(e) + " would join nodes " +
                  Num(n1) + " and " + Num(n2) + ", outside 1.." + Num(nn_) + " (PROB declares " +
                  Plural(nn_, "node", "nodes") + ")");
          break;
        }
        std::string problem = AttachmentProblem(model_, static_cast<int>(n1));
        if (problem.empty()) problem = AttachmentProblem(model_, static_cast<int>(n2));
        if (!problem.empty()) {
          Err(r, "ELEM", 7, "KSKP", "generated element " + Num(e) + ": " + problem);
          break;
        }
        Element g = base;
        g.id = ElementId{e};
        g.nodes = {NodeId{static_cast<int>(n1)}, NodeId{static_cast<int>(n2)}};
        g.source = {base.source.record_index, true};
        model_.elements[static_cast<std::size_t>(e - 1)] = g;
      }
    }
    if (ok) model_.elements[static_cast<std::size_t>(r.number - 1)] = el;
    previous = r.number;
    previous_ok = ok;
  }
  if (previous < ne_) {
    Err(recs.back(), "ELEM", 1, "I",
        "ELEMENT GENERATION ERROR: the last element was not input (the last ELEM record gives "
        "element " +
            Num(previous) + ", PROB declares " + Plural(ne_, "element", "elements") +
            ", section 6.6 note 1)");
  }
  // An element left undefined by an error keeps id 0; make sure the model is not returned.
  for (const Element& e : model_.elements) {
    if (!e.id.valid()) {
      failed_ = true;
      break;
    }
  }
}

void Builder::Tensions() {
  tens_record_.assign(static_cast<std::size_t>(ne_), -1);
  const int ncat = static_cast<int>(catenaries_.size());
  for (std::size_t t = 0; t < def_.tens.size(); ++t) {
    const deck::TensRecord& r = def_.tens[t];
    if (r.first_element <= 0 || r.last_element <= 0) {
      failed_ = true;
      continue;
    }
    bool range_ok = true;
    if (r.first_element > ne_) {
      Err(r, "TENS", 1, "LBEG", ElementOutOfRange(r.first_element));
      range_ok = false;
    }
    if (r.last_element > ne_ && r.last_element != r.first_element) {  // LEND defaults to LBEG
      Err(r, "TENS", 2, "LEND", ElementOutOfRange(r.last_element));
      range_ok = false;
    }
    const LineCatenary* cat = nullptr;
    const int n = r.catenary_line;
    if (n > 0) {
      if (n > ncat) {
        Err(r, "TENS", 4, "LCODE",
            "catenary " + Num(n) + " is not defined (the LINE records define " +
                Plural(ncat, "catenary", "catenaries") + ")");
        continue;
      }
      if (catenary_order_[static_cast<std::size_t>(n - 1)] > tens_order_[t]) {
        const RecordRef& line_ref =
            def_.order[static_cast<std::size_t>(catenary_order_[static_cast<std::size_t>(n - 1)])];
        Err(r, "TENS", 4, "LCODE",
            "the TENS record must not precede the LINE record that generates catenary " + Num(n) +
                " (section 6.17 note 2), but " +
                deck::RecordLabel("LINE",
                                  def_.line[static_cast<std::size_t>(line_ref.index)].ordinal) +
                " comes after it");
        continue;
      }
      if (!catenaries_[static_cast<std::size_t>(n - 1)]) {
        failed_ = true;  // the catenary's own error was reported
        continue;
      }
      cat = &*catenaries_[static_cast<std::size_t>(n - 1)];
    }
    if (!range_ok) continue;
    bool reported = false;
    const bool walked = ForRange(r.first_element, r.last_element, r.increment, [&](int e) {
      Element& el = model_.elements[static_cast<std::size_t>(e - 1)];
      if (!el.id.valid() || reported) return;
      double tension = r.tension;
      if (cat != nullptr) {
        if (!nodes_complete_) return;
        const double span = cat->layout.span();
        const double tol = 1e-6 * std::max(span, 1.0);
        double x[2];
        for (int k = 0; k < 2; ++k) {
          x[k] = cat->PlaneX(model_.nodes[static_cast<std::size_t>(el.nodes[k].index())].position);
          if (x[k] < -tol || x[k] > span + tol) {
            Err(r, "TENS", 4, "LCODE",
                "element " + Num(e) + " is not on catenary " + Num(n) + ": its node " +
                    Num(el.nodes[k].number) +
                    " lies outside the catenary's horizontal span "
                    "from node " +
                    Num(cat->low_node.number) + " to node " + Num(cat->high_node.number));
            reported = true;
            return;
          }
          x[k] = std::clamp(x[k], 0.0, span);
        }
        tension = cat->layout.TensionAtArcMidpoint(std::min(x[0], x[1]), std::max(x[0], x[1]));
      } else if (tension < 0.0 && el.kind != ElementKind::kCompression) {
        Err(r, "TENS", 5, "SIG",
            "element " + Num(e) +
                " cannot support compression (KOMP = " + Num(static_cast<int>(el.kind)) +
                ") and cannot have the initial tension " + common::FormatG(tension, 10));
        reported = true;
        return;
      }
      el.initial_tension = tension;
      tens_record_[static_cast<std::size_t>(e - 1)] = static_cast<int>(t);
    });
    if (!walked) {
      Err(r, "TENS", 3, "LINC",
          "LINC = " + Num(r.increment) + " does not lead from LBEG = " + Num(r.first_element) +
              " to LEND = " + Num(r.last_element));
    }
  }
}

// Section 6.6 note 2: unstretched lengths and tensions from ISIGO (l = the distance between
// the element's initial node positions).
//   ISIGO 0: l0 = l / (1 + eps(SIG)), the tension SIG (equilibrium);
//   ISIGO 1: l0 = l, SIG a dummy tension;
//   ISIGO 2: l0 = DSO, tension from the law at eps = (l - l0) / l0 (0 when a tension-only
//            element is slack).
// Catenary elements (KOMP = -1) always take l0 from DSO (note 4); their tension is the SIG (or
// TENS) estimate, since the catenary element computes its own end forces. DSO = -N is the
// unstretched length along LINE catenary N between the element's nodes (for the element's
// material law). An element of zero length (both nodes at one position: the payout element of
// example 8.4 before its mitosis) is accepted: l0 = 0 unless DSO gives one; it starts
// inactive (state.h).
void Builder::InitialState() {
  if (!nodes_complete_) return;
  for (int e = 0; e < ne_; ++e) {
    Element& el = model_.elements[static_cast<std::size_t>(e)];
    if (!el.id.valid()) continue;
    const deck::ElemRecord& rec = def_.elem[static_cast<std::size_t>(el.source.record_index)];
    const auto who = [&] {
      return (el.source.generated ? "generated element " : "element ") + Num(e + 1);
    };
    const Material& m = model_.materials[static_cast<std::size_t>(el.material_index)];
    const Eigen::Vector3d& p1 =
        model_.nodes[static_cast<std::size_t>(el.nodes[0].index())].position;
    const Eigen::Vector3d& p2 =
        model_.nodes[static_cast<std::size_t>(el.nodes[1].index())].position;
    const double l = (p2 - p1).norm();
    if (!std::isfinite(l)) {
      Err(rec, "ELEM", 2, "IT1",
          who() + ": " + TooFarApart(el.nodes[0].number, el.nodes[1].number));
      continue;
    }
    el.initial_length = l;
    const physics::Compression compression = el.kind == ElementKind::kCompression
                                                 ? physics::Compression::kSupported
                                                 : physics::Compression::kTensionOnly;
    const bool uses_dso =
        model_.initial_state == InitialState::kGuessedDeformed || el.kind == ElementKind::kCatenary;
    double l0 = l;
    double tension = el.initial_tension;
    if (uses_dso) {
      if (el.catenary_line > 0) {
        const auto& opt = catenaries_[static_cast<std::size_t>(el.catenary_line - 1)];
        if (!opt) {
          failed_ = true;
          continue;
        }
        const LineCatenary& cat = *opt;
        const double span = cat.layout.span();
        const double tol = 1e-6 * std::max(span, 1.0);
        double x[2] = {cat.PlaneX(p1), cat.PlaneX(p2)};
        bool on = true;
        for (int k = 0; k < 2 && on; ++k) {
          if (x[k] < -tol || x[k] > span + tol) {
            Err(rec, "ELEM", 10, "DSO",
                who() + " is not on catenary " + Num(el.catenary_line) + ": its node " +
                    Num(el.nodes[k].number) +
                    " lies outside the catenary's horizontal span "
                    "from node " +
                    Num(cat.low_node.number) + " to node " + Num(cat.high_node.number));
            on = false;
          }
          x[k] = std::clamp(x[k], 0.0, span);
        }
        if (!on) continue;
        l0 = std::abs(
            cat.layout.UnstretchedLength(std::min(x[0], x[1]), std::max(x[0], x[1]), m.law));
        if (!(l0 > 0.0) && l > 0.0) {
          Err(rec, "ELEM", 10, "DSO",
              who() + " has no length along catenary " + Num(el.catenary_line));
          continue;
        }
      } else {
        l0 = el.unstretched_length;
      }
      if (el.kind != ElementKind::kCatenary && l0 > 0.0) {
        const double strain = (l - l0) / l0;
        tension = m.law.Tension(strain, compression);
        if (!std::isfinite(tension)) {
          Err(rec, "ELEM", 10, "DSO",
              who() + ": the unstretched length " + common::FormatG(l0, 10) + " gives the strain " +
                  common::FormatG(strain, 10) + ", at which the tension is " +
                  common::FormatG(tension, 10) +
                  ", not a finite number (ISIGO = 2: expected an unstretched length nearer the "
                  "element's length " +
                  common::FormatG(l, 10) + ")");
          continue;
        }
      }
    } else if (model_.initial_state == InitialState::kEquilibrium) {
      const double strain = m.law.StrainAt(tension, compression);
      if (!std::isfinite(strain) || !(1.0 + strain > 0.0)) {
        Err(rec, "ELEM", 9, "SIG",
            who() + ": the initial tension " + common::FormatG(tension, 10) + " gives the strain " +
                common::FormatG(strain, 10) + ", which leaves no unstretched length (ISIGO = 0)");
        continue;
      }
      l0 = l / (1.0 + strain);
    }
    // ISIGO 1, 2: SIG (or TENS) are dummy tensions (6.6 note 2), kept for the solvers' first
    // tangent (solve/force_model.h) even where ISIGO 2 computes the actual tension.
    if (model_.initial_state != InitialState::kEquilibrium) el.dummy_tension = el.initial_tension;
    el.unstretched_length = l0;
    el.initial_tension = tension;
  }
}

void Builder::StrumStrings() {
  for (std::size_t i = 0; i < def_.stru.size(); ++i) {
    const deck::StruRecord& r = def_.stru[i];
    if (r.count <= 0) {
      failed_ = true;  // reported by the parser
      continue;
    }
    StrumString s;
    s.record_index = static_cast<int>(i);
    int previous = 0;
    for (std::size_t k = 0; k < r.elements.size(); ++k) {
      const int e = r.elements[k];
      const int word = 2 + static_cast<int>(k);
      const std::string name = "KSTRNG" + Num(static_cast<long long>(k) + 1);
      if (e <= 0) {
        failed_ = true;
        previous = 0;
        continue;
      }
      if (e > ne_) {
        Err(r, "STRU", word, name, ElementOutOfRange(e));
        previous = 0;
        continue;
      }
      // Note 1 and word 2: contiguous elements, in sequence along the string.
      if (previous > 0) {
        const Element& a = model_.elements[static_cast<std::size_t>(previous - 1)];
        const Element& b = model_.elements[static_cast<std::size_t>(e - 1)];
        if (a.id.valid() && b.id.valid() && a.nodes[0] != b.nodes[0] && a.nodes[0] != b.nodes[1] &&
            a.nodes[1] != b.nodes[0] && a.nodes[1] != b.nodes[1]) {
          Err(r, "STRU", word, name,
              "element " + Num(e) + " does not share a node with element " + Num(previous) +
                  " listed before it: a strum string lists contiguous elements in sequence "
                  "(section 6.16)");
        }
      }
      s.elements.push_back(ElementId{e});
      previous = e;
    }
    model_.strum_strings.push_back(std::move(s));
  }
}

}  // namespace seadyn::model::builder_internal
