// The PAYO records of a DYN or TSSS read and checked into payout ends (7.1.11 notes 2-4),
// against the model and the start State.

#include <cmath>
#include <string>
#include <vector>

#include "seadyn/common/format.h"
#include "seadyn/physics/time_function.h"
#include "subanalysis_builder_internal.h"

namespace seadyn::model::subanalysis_internal {

namespace {

std::string Fmt(double v) { return common::FormatG(v); }
const char* DirectionName(int j) {
  static const char* const kNames[] = {"X", "Y", "Z"};
  return kNames[j];
}
std::string ElementName(int e) { return "element " + Num(e + 1); }
std::string NodeName(int n) { return "node " + Num(n + 1); }

/// The end of element `e` (0-based) that is not node `n` (0-based), or −1 when `e` does not
/// end at `n`. (An element with both ends at `n` returns `n`.)
int OtherEnd(const Model& m, int e, int n) {
  const Element& el = m.elements[U(e)];
  const int a = el.nodes[0].index();
  const int b = el.nodes[1].index();
  if (a == n) return b;
  if (b == n) return a;
  return -1;
}

/// Reads the PAYO records one by one; every error is reported at its record and word.
class PayoutEndReader {
 public:
  PayoutEndReader(const Model& model, const deck::Sao& sao, const State& start,
                  const physics::UserModels* user, const std::string& sao_label,
                  deck::SetupErrors* errors)
      : model_(model),
        sao_(sao),
        start_(start),
        user_(user),
        sao_label_(sao_label),
        errors_(*errors),
        nn_(model.node_count()),
        ne_(model.element_count()),
        element_owner_(U(ne_), -1),
        node_owner_(U(nn_), -1) {}

  /// The end of PAYO record k.
  PayoutEnd Read(std::size_t k);

 private:
  bool ReadWords();
  void ReadTimeFunction(PayoutEnd* end);
  bool CheckPayoutNodeAndElement(int p, int e);
  void ReadGrowthReserve(int p);
  void ReadReelInChain(int p, int e, PayoutEnd* end);
  void ClaimElement(int e, int word, const char* name);
  void ClaimNode(int n, int word, const char* name);

  const Model& model_;
  const deck::Sao& sao_;
  const State& start_;
  const physics::UserModels* user_;
  const std::string& sao_label_;
  deck::SetupErrors& errors_;
  const int nn_, ne_;
  std::vector<int> element_owner_;  // end index claiming each element
  std::vector<int> node_owner_;
  // The record being read.
  const deck::PayoRecord* rec_ = nullptr;
  std::string label_;
  int end_index_ = 0;
};

void PayoutEndReader::ClaimElement(int e, int word, const char* name) {
  if (element_owner_[U(e)] >= 0 && element_owner_[U(e)] != end_index_) {
    errors_.Word(
        rec_->raw, label_, word, name,
        ElementName(e) + " belongs to PAYO record " + Num(element_owner_[U(e)] + 1) + " as well");
  }
  element_owner_[U(e)] = end_index_;
}

void PayoutEndReader::ClaimNode(int n, int word, const char* name) {
  if (node_owner_[U(n)] >= 0 && node_owner_[U(n)] != end_index_) {
    errors_.Word(
        rec_->raw, label_, word, name,
        NodeName(n) + " belongs to PAYO record " + Num(node_owner_[U(n)] + 1) + " as well");
  }
  node_owner_[U(n)] = end_index_;
}

PayoutEnd PayoutEndReader::Read(std::size_t k) {
  const deck::PayoRecord& rec = sao_.payo[k];
  rec_ = &rec;
  label_ = sao_label_ + ", " + deck::RecordLabel("PAYO", int(k) + 1);
  end_index_ = static_cast<int>(k);
  PayoutEnd end;
  end.label = label_;
  end.rate = rec.rate;
  end.mitosis_length = rec.mitosis_length;
  end.element_increment = rec.element_increment;
  end.growth_elements = rec.grow;
  const int p = rec.node - 1;
  const int e = rec.element - 1;
  const bool defined = ReadWords();
  ReadTimeFunction(&end);
  if (!defined) return end;
  ClaimNode(p, 2, "JOP");
  ClaimElement(e, 3, "JPELT");
  if (!CheckPayoutNodeAndElement(p, e)) return end;
  end.node = p;
  end.element = e;
  const double l0 = start_.unstretched_lengths[e];
  if (!(l0 > 0.0)) {
    errors_.Word(rec.raw, label_, 3, "JPELT",
                 ElementName(e) + " has unstretched length " + Fmt(l0) +
                     ": the payout element needs a positive length");
  }
  ReadGrowthReserve(p);
  ReadReelInChain(p, e, &end);
  return end;
}

bool PayoutEndReader::ReadWords() {
  // Words 2-8; false when the node or element is undefined or NELPOI is 0.
  const deck::PayoRecord& rec = *rec_;
  bool ok = true;
  if (rec.node < 1 || rec.node > nn_) {
    errors_.Word(rec.raw, label_, 2, "JOP",
                 common::NotDeclared("node " + Num(rec.node), nn_, "node"));
    ok = false;
  }
  if (rec.element < 1 || rec.element > ne_) {
    errors_.Word(rec.raw, label_, 3, "JPELT",
                 common::NotDeclared("element " + Num(rec.element), ne_, "element"));
    ok = false;
  }
  if (!std::isfinite(rec.rate)) {
    errors_.Word(rec.raw, label_, 4, "PAYV", "the payout rate is not finite");
  }
  if (!(rec.mitosis_length >= 0.0) || !std::isfinite(rec.mitosis_length)) {
    errors_.Word(rec.raw, label_, 5, "AMAXL",
                 "expected a mitosis length >= 0, found " + Fmt(rec.mitosis_length));
  }
  if (rec.grow < 0) {
    errors_.Word(rec.raw, label_, 6, "NGROW", "expected a count >= 0, found " + Num(rec.grow));
  }
  if (rec.shrink < 0) {
    errors_.Word(rec.raw, label_, 7, "NSHRINK", "expected a count >= 0, found " + Num(rec.shrink));
  }
  if (rec.element_increment == 0 && (rec.grow > 0 || rec.shrink > 0)) {
    errors_.Word(rec.raw, label_, 8, "NELPOI", "the element increment must not be 0");
    ok = false;
  }
  return ok;
}

void PayoutEndReader::ReadTimeFunction(PayoutEnd* end) {
  const deck::PayoRecord& rec = *rec_;
  if (rec.time_function <= 0) return;
  const int index = model_.FindTimeFunction(rec.time_function);
  if (index < 0) {
    errors_.Word(rec.raw, label_, 9, "NPOVRY",
                 "time function " + Num(rec.time_function) + " is not defined by a TFUN record");
    return;
  }
  std::string why;
  if (!physics::CheckTimeFunction(model_.time_functions[U(index)], user_, &why)) {
    errors_.Word(rec.raw, label_, 9, "NPOVRY", why);
    return;
  }
  end->time_function = index;
}

bool PayoutEndReader::CheckPayoutNodeAndElement(int p, int e) {
  const deck::PayoRecord& rec = *rec_;
  // 7.1.11 note 4: payout only at fixed or moved nodes, all three components.
  const deck::MoveRecord* move = nullptr;
  for (const deck::MoveRecord& m : sao_.move) {
    if (m.node == rec.node) move = &m;
  }
  for (int j = 0; j < 3; ++j) {
    const bool moved = move != nullptr && move->components[U(j)].motion != MotionCode::kNone;
    if (start_.fixity[U(3 * p + j)] == Constraint::kFree && !moved) {
      errors_.Word(rec.raw, label_, 2, "JOP",
                   NodeName(p) + " is free in " + DirectionName(j) +
                       " and not moved by a MOVE record: payout can occur only at fixed "
                       "or moved nodes (7.1.11 note 4)");
      break;
    }
  }
  bool ok = true;
  if (!start_.active[U(e)]) {
    errors_.Word(rec.raw, label_, 3, "JPELT",
                 ElementName(e) +
                     " is inactive (zero length): the payout element must be "
                     "active");
    ok = false;
  }
  const int inner = OtherEnd(model_, e, p);
  if (inner < 0 || inner == p) {
    const Element& el = model_.elements[U(e)];
    errors_.Word(rec.raw, label_, 3, "JPELT",
                 ElementName(e) + " does not end at payout node " + Num(rec.node) +
                     " (it joins nodes " + Num(el.nodes[0].number) + " and " +
                     Num(el.nodes[1].number) + ")");
    ok = false;
  }
  return ok;
}

void PayoutEndReader::ReadGrowthReserve(int p) {
  // JPELT + k NELPOI, each joining the payout node before it to a reserved node (7.1.11
  // note 2).
  const deck::PayoRecord& rec = *rec_;
  int previous_node = p;
  for (int g = 1; g <= rec.grow; ++g) {
    const int number = rec.element + g * rec.element_increment;
    const std::string which = " (JPELT " + Num(rec.element) + " + " + Num(g) + " x NELPOI " +
                              Num(rec.element_increment) + ", reserved for growth)";
    if (number < 1 || number > ne_) {
      errors_.Word(rec.raw, label_, 6, "NGROW",
                   common::NotDeclared("element " + Num(number) + which, ne_, "element"));
      return;
    }
    const int r = number - 1;
    ClaimElement(r, 6, "NGROW");
    if (start_.active[U(r)]) {
      errors_.Word(rec.raw, label_, 6, "NGROW",
                   ElementName(r) + which +
                       " is active: elements reserved for payout start inactive, their "
                       "nodes at the payout node's position (7.1.11 note 2)");
      return;
    }
    const int q = OtherEnd(model_, r, previous_node);
    if (q < 0 || q == previous_node) {
      const Element& el = model_.elements[U(r)];
      errors_.Word(rec.raw, label_, 6, "NGROW",
                   ElementName(r) + which + " does not join " + NodeName(previous_node) +
                       " (the payout node when it enters; it joins nodes " +
                       Num(el.nodes[0].number) + " and " + Num(el.nodes[1].number) + ")");
      return;
    }
    ClaimNode(q, 6, "NGROW");
    for (int j = 0; j < 3; ++j) {
      if (start_.fixity[U(3 * q + j)] == Constraint::kFree ||
          start_.fixity[U(3 * q + j)] == Constraint::kSlave) {
        errors_.Word(rec.raw, label_, 6, "NGROW",
                     NodeName(q) + " of reserved " + ElementName(r) +
                         " has no constraint "
                         "code in " +
                         DirectionName(j) +
                         ": nodes reserved for payout need code 1, 2 or 3 in every "
                         "component (7.1.11 note 2)");
        return;
      }
    }
    previous_node = q;
  }
}

void PayoutEndReader::ReadReelInChain(int p, int e, PayoutEnd* end) {
  // The elements for reel-in: JPELT − k NELPOI, sequentially connected (note 3).
  const deck::PayoRecord& rec = *rec_;
  std::vector<int> behind;
  int inner_node = OtherEnd(model_, e, p);
  int outer_element = e;
  for (int s = 1; s <= rec.shrink; ++s) {
    const int number = rec.element - s * rec.element_increment;
    const std::string which = " (JPELT " + Num(rec.element) + " - " + Num(s) + " x NELPOI " +
                              Num(rec.element_increment) + ", for reel-in)";
    if (number < 1 || number > ne_) {
      errors_.Word(rec.raw, label_, 7, "NSHRINK",
                   common::NotDeclared("element " + Num(number) + which, ne_, "element"));
      break;
    }
    const int f = number - 1;
    ClaimElement(f, 7, "NSHRINK");
    if (!start_.active[U(f)]) {
      errors_.Word(rec.raw, label_, 7, "NSHRINK",
                   ElementName(f) + which +
                       " is inactive: the elements for reel-in must be active portions of "
                       "the structure (7.1.11 note 3)");
      break;
    }
    const int b = OtherEnd(model_, f, inner_node);
    if (b < 0 || b == inner_node) {
      errors_.Word(rec.raw, label_, 7, "NSHRINK",
                   ElementName(f) + which + " does not join " + NodeName(inner_node) + " of " +
                       ElementName(outer_element) +
                       ": the elements for reel-in must be connected in sequence to the "
                       "reel-in point (7.1.11 note 3)");
      break;
    }
    int others = 0;
    for (int x = 0; x < ne_; ++x) {
      if (x == f || x == outer_element || !start_.active[U(x)]) continue;
      if (OtherEnd(model_, x, inner_node) >= 0) ++others;
    }
    if (others > 0) {
      errors_.Word(rec.raw, label_, 7, "NSHRINK",
                   NodeName(inner_node) + " between " + ElementName(f) + " and " +
                       ElementName(outer_element) + " has " + Num(others) + " more active element" +
                       (others == 1 ? "" : "s") +
                       ": the elements for reel-in must be connected without branches "
                       "(7.1.11 note 3)");
      break;
    }
    ClaimNode(inner_node, 7, "NSHRINK");
    behind.push_back(f);
    outer_element = f;
    inner_node = b;
  }
  end->chain.assign(behind.rbegin(), behind.rend());
  end->chain.push_back(e);
}

}  // namespace

void SubanalysisReader::ReadPayoutEnds() {
  // The state must fit the model before its codes and lengths are read (Payout::Create says
  // so in the solver's terms).
  if (start_.fixity.size() != U(3 * nn_) || start_.active.size() != U(ne_) ||
      start_.unstretched_lengths.size() != ne_) {
    return;
  }
  PayoutEndReader reader(model_, sao_, start_, user_models_, sub_.label, &errors_);
  for (std::size_t k = 0; k < sao_.payo.size(); ++k) sub_.payout_ends.push_back(reader.Read(k));
}

}  // namespace seadyn::model::subanalysis_internal
