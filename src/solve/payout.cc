#include "seadyn/solve/payout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "payout_internal.h"
#include "seadyn/physics/time_function.h"
#include "seadyn/physics/user_models.h"

namespace seadyn::solve {

using namespace payout_internal;  // NOLINT(build/namespaces): the file's own helpers

namespace {

using model::Constraint;
using model::ElementId;
using model::NodeId;

/// At most this many events per end in one Advance (a rate × step far above AMAXL would
/// otherwise loop long; the rest follow in the next Advance).
constexpr int kMaxEventsPerAdvance = 64;
/// "Exceeds" and "less than" of 7.1.11 note 1 with a relative margin, so that a length that
/// reaches the threshold exactly (a rate × step that divides AMAXL, as table 8-9's 2 ft/s ×
/// 100 s into 5000 ft) does not split or merge on rounding noise: it does on the next step.
constexpr double kThresholdMargin = 1e-12;

std::array<Constraint, 3> CodesOf(const model::State& s, int node) {
  return {s.fixity[U(3 * node)], s.fixity[U(3 * node + 1)], s.fixity[U(3 * node + 2)]};
}
void SetCodes(model::State* s, int node, const std::array<Constraint, 3>& codes) {
  for (int j = 0; j < 3; ++j) s->fixity[U(3 * node + j)] = codes[U(j)];
}
constexpr std::array<Constraint, 3> kHeld{Constraint::kFixedNoRelease, Constraint::kFixedNoRelease,
                                          Constraint::kFixedNoRelease};
constexpr std::array<Constraint, 3> kFreeCodes{Constraint::kFree, Constraint::kFree,
                                               Constraint::kFree};

bool SizesMatch(const model::Model& m, const model::State& s) {
  const int nn = m.node_count();
  const int ne = m.element_count();
  return s.positions.size() == 3 * nn && s.velocities.size() == 3 * nn &&
         s.fixity.size() == U(3 * nn) && s.unstretched_lengths.size() == ne &&
         s.tensions.size() == ne && s.active.size() == U(ne);
}

/// The optional time-domain vectors of the State (DYN): per node (3 NN) accelerations, per
/// element (NE) Maxwell-branch tensions. Empty vectors are left alone.
bool HasAccelerations(const model::State& s) {
  return s.accelerations.size() == s.positions.size();
}
bool HasViscous(const model::State& s) {
  return s.viscous_tensions.size() == s.unstretched_lengths.size();
}
/// Node `to` takes node `from`'s kinematics (position, velocity, acceleration when kept).
void CopyNode(model::State* s, int from, int to) {
  s->positions.segment<3>(3 * to) = s->positions.segment<3>(3 * from);
  s->velocities.segment<3>(3 * to) = s->velocities.segment<3>(3 * from);
  if (HasAccelerations(*s)) {
    s->accelerations.segment<3>(3 * to) = s->accelerations.segment<3>(3 * from);
  }
}
/// Puts node `n` at the material point of the element from `b` to `p` (unstretched length
/// `l0`, growing at `rate` L/T with `rate_change` L/T² at the winch end p) at fraction `frac`
/// of l0 from b: with uniform strain x(σ) = x_b + (σ/l0)(x_p − x_b), so for σ = frac·l0 held
///   x = x_b + frac Δx,
///   v = v_b + frac Δv − frac (l0'/l0) Δx,
///   a = a_b + frac Δa − 2 frac (l0'/l0) Δv + frac (2 (l0'/l0)² − l0''/l0) Δx
/// (Δ = p − b). The drift term is the line flowing out of the winch: without it the new node
/// would lag the paid-out material and the short new element would go slack at once.
void PlaceAtDivision(model::State* s, int b, int p, double frac, double l0, double rate,
                     double rate_change, int n) {
  const Eigen::Vector3d dx = s->positions.segment<3>(3 * p) - s->positions.segment<3>(3 * b);
  const Eigen::Vector3d dv = s->velocities.segment<3>(3 * p) - s->velocities.segment<3>(3 * b);
  const double g = l0 > 0.0 ? rate / l0 : 0.0;
  const double h = l0 > 0.0 ? rate_change / l0 : 0.0;
  if (HasAccelerations(*s)) {
    const Eigen::Vector3d ab = s->accelerations.segment<3>(3 * b);
    const Eigen::Vector3d da = s->accelerations.segment<3>(3 * p) - ab;
    s->accelerations.segment<3>(3 * n) =
        ab + frac * da - 2.0 * frac * g * dv + frac * (2.0 * g * g - h) * dx;
  }
  const Eigen::Vector3d xb = s->positions.segment<3>(3 * b);
  const Eigen::Vector3d vb = s->velocities.segment<3>(3 * b);
  s->positions.segment<3>(3 * n) = xb + frac * dx;
  s->velocities.segment<3>(3 * n) = vb + frac * dv - frac * g * dx;
}

bool Fail(std::string* why, std::string text) {
  if (why != nullptr) *why = std::move(text);
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

bool PayoutOptions::IsValid(std::string* why) const {
  if (!(reel_in_length_fraction > 0.0 && reel_in_length_fraction <= 1.0)) {
    return Fail(why,
                "reel_in_length_fraction must be in (0, 1], found " + Fmt(reel_in_length_fraction));
  }
  if (!(min_element_length > 0.0 && min_element_length < reel_in_length_fraction)) {
    return Fail(why, "min_element_length must be in (0, reel_in_length_fraction), found " +
                         Fmt(min_element_length));
  }
  return true;
}

const char* ToString(PayoutEventKind kind) {
  switch (kind) {
    case PayoutEventKind::kMitosis:
      return "mitosis";
    case PayoutEventKind::kGrowth:
      return "growth";
    case PayoutEventKind::kReuse:
      return "reuse";
    case PayoutEventKind::kReelIn:
      return "reel-in";
    case PayoutEventKind::kReserveExhausted:
      return "reserve exhausted";
    case PayoutEventKind::kStop:
      return "stop";
  }
  return "?";
}

bool PayoutReport::topology_changed() const {
  return std::any_of(events.begin(), events.end(),
                     [](const PayoutEvent& e) { return e.topology_changed(); });
}
bool PayoutReport::counts_changed() const {
  return std::any_of(events.begin(), events.end(),
                     [](const PayoutEvent& e) { return e.counts_changed; });
}

// ---------------------------------------------------------------------------------------------
// Topology operations

bool SplitElement(const model::Model& model, ElementId element, NodeId payout_node,
                  ElementId entering, NodeId new_node, double entering_l0, model::State* state,
                  std::string* why, double payout_rate, double payout_rate_change) {
  const int ne = model.element_count();
  const int nn = model.node_count();
  if (state == nullptr || !SizesMatch(model, *state)) {
    return Fail(why, "the state does not match the model's sizes");
  }
  const int e = element.index();
  const int r = entering.index();
  const int p = payout_node.index();
  const int q = new_node.index();
  if (e < 0 || e >= ne || r < 0 || r >= ne || e == r) return Fail(why, "element out of range");
  if (p < 0 || p >= nn || q < 0 || q >= nn || p == q) return Fail(why, "node out of range");
  if (!state->active[U(e)]) return Fail(why, ElementName(e) + " is inactive");
  if (state->active[U(r)]) return Fail(why, ElementName(r) + " is already active");
  const int b = OtherEnd(model, e, p);
  if (b < 0 || b == p) return Fail(why, ElementName(e) + " does not end at " + NodeName(p));
  if (OtherEnd(model, r, p) != q) {
    return Fail(why, ElementName(r) + " does not join " + NodeName(p) + " and " + NodeName(q));
  }
  const double l0 = state->unstretched_lengths[e];
  const double kept = l0 - entering_l0;
  if (!(entering_l0 > 0.0) || !(kept > 0.0) || !std::isfinite(l0)) {
    return Fail(why, "cannot split " + ElementName(e) + " of unstretched length " + Fmt(l0) +
                         " into " + Fmt(kept) + " and " + Fmt(entering_l0));
  }
  CopyNode(state, p, q);
  PlaceAtDivision(state, b, q, kept / l0, l0, payout_rate, payout_rate_change,
                  p);  // q now holds p's old place
  state->unstretched_lengths[e] = kept;
  state->unstretched_lengths[r] = entering_l0;
  state->active[U(r)] = true;
  state->tensions[r] = state->tensions[e];  // same strain in both parts
  if (HasViscous(*state)) state->viscous_tensions[r] = state->viscous_tensions[e];
  return true;
}

bool MergeElement(const model::Model& model, ElementId element, NodeId payout_node,
                  ElementId previous, NodeId inner_node, model::State* state, std::string* why) {
  const int ne = model.element_count();
  const int nn = model.node_count();
  if (state == nullptr || !SizesMatch(model, *state)) {
    return Fail(why, "the state does not match the model's sizes");
  }
  const int e = element.index();
  const int f = previous.index();
  const int p = payout_node.index();
  const int a = inner_node.index();
  if (e < 0 || e >= ne || f < 0 || f >= ne || e == f) return Fail(why, "element out of range");
  if (p < 0 || p >= nn || a < 0 || a >= nn || p == a) return Fail(why, "node out of range");
  if (!state->active[U(e)]) return Fail(why, ElementName(e) + " is inactive");
  if (!state->active[U(f)]) return Fail(why, ElementName(f) + " is inactive");
  if (OtherEnd(model, e, p) != a) {
    return Fail(why, ElementName(e) + " does not join " + NodeName(a) + " and " + NodeName(p));
  }
  const int b = OtherEnd(model, f, a);
  if (b < 0 || b == a) return Fail(why, ElementName(f) + " does not end at " + NodeName(a));
  state->unstretched_lengths[f] += state->unstretched_lengths[e];
  state->unstretched_lengths[e] = 0.0;
  state->active[U(e)] = false;
  state->tensions[e] = 0.0;
  if (HasViscous(*state)) state->viscous_tensions[e] = 0.0;
  CopyNode(state, p, a);
  return true;
}

bool AppendNodeAndElement(model::Model* model, model::State* state, ElementId element,
                          NodeId payout_node, NodeId* node, ElementId* new_element,
                          std::string* why) {
  if (model == nullptr || state == nullptr || !SizesMatch(*model, *state)) {
    return Fail(why, "the state does not match the model's sizes");
  }
  if (model->slave_count > 0) {
    return Fail(why, "the model cannot grow: it has slave nodes, which must be numbered last");
  }
  const int nn = model->node_count();
  const int ne = model->element_count();
  const int e = element.index();
  const int p = payout_node.index();
  if (e < 0 || e >= ne) return Fail(why, "element out of range");
  if (p < 0 || p >= nn) return Fail(why, "node out of range");

  model::Node n = model->nodes[U(p)];
  n.id = NodeId::FromIndex(nn);
  n.master = NodeId{};
  n.role = model::NodeRole::kPoint;
  n.constraints = kHeld;
  n.position = state->positions.segment<3>(3 * p);
  model::Element el = model->elements[U(e)];
  el.id = ElementId::FromIndex(ne);
  el.nodes = {n.id, payout_node};
  el.initial_tension = 0.0;
  el.dummy_tension = 0.0;
  el.unstretched_length = 0.0;
  el.initial_length = 0.0;
  el.catenary_line = 0;
  model->nodes.push_back(n);
  model->elements.push_back(el);
  model->flags.node_count = nn + 1;
  model->flags.element_count = ne + 1;

  const bool accelerations = HasAccelerations(*state);
  const bool viscous = HasViscous(*state);
  const bool origins = state->move_origins.size() == state->positions.size();
  state->positions.conservativeResize(3 * nn + 3);
  state->velocities.conservativeResize(3 * nn + 3);
  if (accelerations) state->accelerations.conservativeResize(3 * nn + 3);
  if (origins) {
    state->move_origins.conservativeResize(3 * nn + 3);
    state->move_origins.segment<3>(3 * nn) = state->positions.segment<3>(3 * p);
  }
  CopyNode(state, p, nn);
  for (int j = 0; j < 3; ++j) state->fixity.push_back(Constraint::kFixedNoRelease);
  if (viscous) {
    state->viscous_tensions.conservativeResize(ne + 1);
    state->viscous_tensions[ne] = 0.0;
  }
  state->unstretched_lengths.conservativeResize(ne + 1);
  state->unstretched_lengths[ne] = 0.0;
  state->tensions.conservativeResize(ne + 1);
  state->tensions[ne] = 0.0;
  state->active.push_back(false);
  if (node != nullptr) *node = n.id;
  if (new_element != nullptr) *new_element = el.id;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Payout

Payout::Payout() = default;
Payout::Payout(Payout&&) noexcept = default;
Payout& Payout::operator=(Payout&&) noexcept = default;
Payout::~Payout() = default;

std::optional<Payout> Payout::Create(const model::Model& model, const model::Subanalysis& sub,
                                     const StaticContext& context, const model::State& start,
                                     const PayoutOptions& options, Summary* failure) {
  Summary local;
  Summary* summary = failure != nullptr ? failure : &local;
  summary->status = SolveStatus::kFailed;
  SetupErrors errors(&context.setup_errors, &summary->messages);
  Payout result;
  result.options_ = options;
  result.sao_label_ = sub.label;
  std::string why;
  if (!options.IsValid(&why)) {
    errors.Add(result.sao_label_ + ": payout options: " + why);
    return std::nullopt;
  }
  if (!SizesMatch(model, start)) {
    errors.Add(result.sao_label_ + ": the start state does not match the model's sizes");
    return std::nullopt;
  }
  bool needs_user = false;
  for (const model::PayoutEnd& spec : sub.payout_ends) {
    End end;
    end.label = spec.label;
    end.base_rate = spec.rate;
    end.amaxl = spec.mitosis_length;
    end.increment = spec.element_increment;
    end.grow_declared = spec.growth_elements;
    end.growth_available = spec.growth_elements;
    end.payout_node = spec.node;
    end.payout_element = spec.element;
    end.start_l0 = start.unstretched_lengths[spec.element];
    end.entry_l0 = end.start_l0;
    for (int e : spec.chain) end.chain.push_back({e, ChainEntry::kStart, -1});
    end.line_length = end.LineLength(start);
    if (spec.time_function >= 0) {
      const model::TimeFunction& f = model.time_functions[U(spec.time_function)];
      if (f.code < 0) needs_user = true;
      end.tfun = static_cast<int>(result.time_functions_.size());
      result.time_functions_.push_back(f);
    }
    result.ends_.push_back(std::move(end));
  }
  const physics::UserModels* user =
      context.user_models != nullptr ? context.user_models : model.user_models.get();
  if (needs_user && user != nullptr) {
    result.evaluator_ = physics::UserModelEvaluator::Create(*user, &why);
    if (result.evaluator_ == nullptr) errors.Add(result.sao_label_ + ": " + why);
  }
  if (errors.any()) return std::nullopt;
  summary->status = SolveStatus::kCompleted;
  return std::optional<Payout>(std::move(result));
}

bool Payout::AddLiveEnd(const model::Model& model, const model::State& state,
                        const LivePayoutEnd& spec, int* index, std::string* why) {
  const std::string label = "live payout end " + Num(live_count_ + 1);
  if (!SizesMatch(model, state)) {
    return Fail(why, label + ": the state does not match the model's sizes");
  }
  const int nn = model.node_count();
  const int ne = model.element_count();
  const int p = spec.node.index();
  const int e = spec.element.index();
  if (p < 0 || p >= nn) {
    return Fail(why,
                label + ": " + common::NotDeclared("node " + Num(spec.node.number), nn, "node"));
  }
  if (e < 0 || e >= ne) {
    return Fail(why, label + ": " +
                         common::NotDeclared("element " + Num(spec.element.number), ne, "element"));
  }
  const int inner = OtherEnd(model, e, p);
  if (inner < 0 || inner == p) {
    return Fail(why, label + ": " + ElementName(e) + " does not end at " + NodeName(p));
  }
  if (!state.active[U(e)] || !(state.unstretched_lengths[e] > 0.0)) {
    return Fail(why, label + ": " + ElementName(e) + " is inactive");
  }
  if (!(spec.element_length > 0.0) || !std::isfinite(spec.element_length)) {
    return Fail(why, label + ": the element length must be positive and finite, found " +
                         Fmt(spec.element_length));
  }
  if (!std::isfinite(spec.rate)) return Fail(why, label + ": the rate is not finite");
  if (std::isnan(spec.min_length) || std::isnan(spec.max_length) ||
      spec.min_length > spec.max_length) {
    return Fail(why, label + ": the length stops are not ordered (" + Fmt(spec.min_length) + " > " +
                         Fmt(spec.max_length) + ")");
  }
  for (const End& other : ends_) {
    for (const End::Link& l : other.chain) {
      if (l.element == e) {
        return Fail(why, label + ": " + ElementName(e) + " belongs to " + other.label);
      }
    }
    if (other.payout_node == p) {
      return Fail(why, label + ": " + NodeName(p) + " belongs to " + other.label);
    }
  }
  End end;
  end.label = label;
  end.live = true;
  end.payout_node = p;
  end.payout_element = e;
  end.base_rate = spec.rate;
  end.amaxl = spec.element_length;
  end.start_l0 = state.unstretched_lengths[e];
  end.entry_l0 = end.start_l0;
  end.chain.push_back({e, ChainEntry::kStart, -1});
  end.min_length = spec.min_length;
  end.max_length = spec.max_length;
  end.line_length = end.LineLength(state);
  ends_.push_back(std::move(end));
  ++live_count_;
  if (index != nullptr) *index = end_count() - 1;
  return true;
}

int Payout::end_count() const { return static_cast<int>(ends_.size()); }

PayoutEndStatus Payout::status(int end) const {
  const End& e = ends_[U(end)];
  PayoutEndStatus s;
  s.payout_node = NodeId::FromIndex(e.payout_node);
  s.payout_element = ElementId::FromIndex(e.payout_element);
  s.line_length = e.line_length;
  s.paid_out = e.paid_out;
  s.rate = e.last_rate;
  s.growth_available = e.growth_available;
  s.reel_in_available = static_cast<int>(e.chain.size()) - 1;
  s.mitoses = e.mitoses;
  s.reel_ins = e.reel_ins;
  s.live = e.live;
  s.at_stop = e.at_stop;
  return s;
}

const std::string& Payout::end_label(int end) const { return ends_[U(end)].label; }

bool Payout::SetRate(int end, double rate) {
  if (!std::isfinite(rate)) return false;
  ends_[U(end)].has_override = true;
  ends_[U(end)].override_rate = rate;
  return true;
}

void Payout::ClearRate(int end) { ends_[U(end)].has_override = false; }

bool Payout::SetStops(int end, double min_length, double max_length) {
  if (std::isnan(min_length) || std::isnan(max_length) || min_length > max_length) return false;
  ends_[U(end)].min_length = min_length;
  ends_[U(end)].max_length = max_length;
  return true;
}

bool Payout::RateAt(int end, double t, double* rate, std::string* why) {
  const End& e = ends_[U(end)];
  if (e.has_override) {
    *rate = e.override_rate;
    return true;
  }
  double factor = 1.0;
  if (e.tfun >= 0) {
    physics::TimeFunctionValue value;
    if (!physics::EvaluateTimeFunction(time_functions_[U(e.tfun)], t, evaluator_.get(), &value,
                                       why)) {
      *rate = 0.0;
      return false;
    }
    factor = value.value;
  }
  *rate = e.base_rate * factor;
  if (!std::isfinite(*rate)) {
    *rate = 0.0;
    return Fail(why, e.label + ": the payout rate at T = " + Fmt(t) + " is not finite");
  }
  return true;
}

bool Payout::PreviewLength(int index, double t0, double t1, const model::State& state, double* l0,
                           std::string* why, double* line_change) {
  const End& end = ends_[U(index)];
  const int e = end.payout_element;
  *l0 = state.unstretched_lengths[e];
  if (line_change != nullptr) *line_change = 0.0;
  double r0 = 0.0;
  double r1 = 0.0;
  if (!RateAt(index, t0, &r0, why) || !RateAt(index, t1, &r1, why)) return false;
  double delta = 0.5 * (r0 + r1) * (t1 - t0);
  const double line = end.LineLength(state);
  if (delta > 0.0 && line + delta > end.max_length) {
    delta = std::max(0.0, end.max_length - line);
  } else if (delta < 0.0 && line + delta < end.min_length) {
    delta = std::min(0.0, end.min_length - line);
  }
  if (line_change != nullptr) *line_change = delta;
  const double floor = options_.min_element_length * (end.amaxl > 0.0 ? end.amaxl : end.start_l0);
  *l0 = std::max(*l0 + delta, delta < 0.0 ? floor : 0.0);
  return true;
}

Payout::Snapshot::Snapshot() = default;
Payout::Snapshot::Snapshot(const Snapshot&) = default;
Payout::Snapshot::Snapshot(Snapshot&&) noexcept = default;
Payout::Snapshot& Payout::Snapshot::operator=(const Snapshot&) = default;
Payout::Snapshot& Payout::Snapshot::operator=(Snapshot&&) noexcept = default;
Payout::Snapshot::~Snapshot() = default;

Payout::Snapshot Payout::Save() const {
  Snapshot s;
  s.ends_ = ends_;
  return s;
}

bool Payout::Restore(const Snapshot& snapshot) {
  if (snapshot.ends_.size() != ends_.size()) return false;
  ends_ = snapshot.ends_;
  return true;
}

bool Payout::Advance(double t0, double t1, model::Model* model, model::State* state,
                     PayoutReport* report, std::string* why) {
  report->events.clear();
  if (ends_.empty()) return true;
  if (!SizesMatch(*model, *state)) {
    return Fail(why, sao_label_ + ": payout: the state does not match the model's sizes");
  }
  // Rates first, so that a failing TFUN changes nothing.
  for (int i = 0; i < end_count(); ++i) {
    double r0 = 0.0;
    double r1 = 0.0;
    if (!RateAt(i, t0, &r0, why) || !RateAt(i, t1, &r1, why)) return false;
  }
  for (int i = 0; i < end_count(); ++i) {
    if (!AdvanceEnd(i, t0, t1, model, state, report, why)) return false;
  }
  return true;
}

bool Payout::AdvanceEnd(int i, double t0, double t1, model::Model* model, model::State* state,
                        PayoutReport* report, std::string* why) {
  End& end = ends_[U(i)];
  double r0 = 0.0;
  double r1 = 0.0;
  RateAt(i, t0, &r0);
  RateAt(i, t1, &r1);
  const double requested = 0.5 * (r0 + r1) * (t1 - t0);
  double delta = requested;
  const double line = end.LineLength(*state);
  bool stopped = false;  // at a line length stop (max when delta > 0, min when < 0)
  if (delta > 0.0 && line + delta > end.max_length) {
    delta = std::max(0.0, end.max_length - line);
    stopped = true;
  } else if (delta < 0.0 && line + delta < end.min_length) {
    delta = std::min(0.0, end.min_length - line);
    stopped = true;
  }
  state->unstretched_lengths[end.payout_element] += delta;
  end.paid_out += delta;
  end.last_rate = stopped ? 0.0 : r1;
  end.last_rate_change = stopped || !(t1 > t0) ? 0.0 : (r1 - r0) / (t1 - t0);
  if (delta > 0.0 && end.amaxl > 0.0) {
    if (!GrowthEvents(i, t1, model, state, report, why)) return false;
  } else if (delta < 0.0 && end.amaxl > 0.0) {
    int events = 0;
    while (events < kMaxEventsPerAdvance && end.chain.size() > 1 &&
           state->unstretched_lengths[end.payout_element] <
               options_.reel_in_length_fraction * end.amaxl * (1.0 - kThresholdMargin)) {
      if (!ReelIn(i, t1, model, state, report, why)) return false;
      ++events;
    }
  }
  bool at_floor = false;
  double floor = 0.0;
  if (delta < 0.0) {
    floor = options_.min_element_length * (end.amaxl > 0.0 ? end.amaxl : end.start_l0);
    const int e = end.payout_element;
    if (state->unstretched_lengths[e] < floor) {
      end.paid_out += floor - state->unstretched_lengths[e];
      state->unstretched_lengths[e] = floor;
      at_floor = true;
      end.last_rate = 0.0;
    }
  }
  // One kStop event on reaching a stop (the floor's message when both apply).
  if ((stopped || at_floor) && !end.at_stop) ReportStop(i, t1, at_floor, floor, requested, report);
  end.at_stop = stopped || at_floor;
  end.line_length = end.LineLength(*state);
  return true;
}

bool Payout::GrowthEvents(int i, double t1, model::Model* model, model::State* state,
                          PayoutReport* report, std::string* why) {
  End& end = ends_[U(i)];
  for (int events = 0; events < kMaxEventsPerAdvance; ++events) {
    const int e = end.payout_element;
    const double l0 = state->unstretched_lengths[e];
    const bool reserved = end.growth_available > 0;
    const bool grow_live = !reserved && (end.live || options_.grow_without_reserve);
    // Rule A/B of note 1 (the entering element's material: the reserved one, or the payout
    // element's own for live growth).
    bool same_material = true;
    if (reserved) {
      const int r = e + end.increment;
      if (r >= 0 && r < model->element_count()) {
        same_material =
            model->elements[U(r)].material_index == model->elements[U(e)].material_index;
      }
    }
    const double ref = (end.mitoses == 0 || !same_material) ? end.entry_l0 : end.amaxl;
    if (!(l0 > (end.amaxl + ref) * (1.0 + kThresholdMargin))) return true;
    if (reserved) {
      if (!Mitosis(i, t1, model, state, report, why)) return false;
    } else if (grow_live) {
      if (!LiveGrowth(i, t1, model, state, report, why)) return false;
    } else {
      if (!end.exhausted_reported) ReportExhausted(i, t1, l0, ref, report);
      return true;
    }
  }
  return true;
}

void Payout::ReportExhausted(int i, double t1, double l0, double ref, PayoutReport* report) {
  End& end = ends_[U(i)];
  const int e = end.payout_element;
  PayoutEvent ev;
  ev.kind = PayoutEventKind::kReserveExhausted;
  ev.end = i;
  ev.time = t1;
  ev.old_payout_element = ev.new_payout_element = ElementId::FromIndex(e);
  ev.old_payout_node = ev.new_payout_node = NodeId::FromIndex(end.payout_node);
  ev.message = end.label + ", word 6 (NGROW): RESERVE EXHAUSTED at T = " + Fmt(t1) +
               ": no element is left for growth (NGROW " + Num(end.grow_declared) +
               "): " + ElementName(e) + " grows on past the mitosis length (" + Fmt(l0) + " > " +
               Fmt(end.amaxl) + " + " + Fmt(ref) + ")";
  report->events.push_back(std::move(ev));
  end.exhausted_reported = true;
}

void Payout::ReportStop(int i, double t1, bool at_floor, double floor, double requested,
                        PayoutReport* report) const {
  const End& end = ends_[U(i)];
  std::string what;
  if (at_floor) {
    what = ElementName(end.payout_element) + " reached its minimum unstretched length " +
           Fmt(floor) + " and no element is left for reel-in: reel-in held";
  } else if (requested > 0.0) {
    what = "the line length reached its maximum " + Fmt(end.max_length) + ": payout held";
  } else {
    what = "the line length reached its minimum " + Fmt(end.min_length) + ": reel-in held";
  }
  PayoutEvent ev;
  ev.kind = PayoutEventKind::kStop;
  ev.end = i;
  ev.time = t1;
  ev.old_payout_element = ev.new_payout_element = ElementId::FromIndex(end.payout_element);
  ev.old_payout_node = ev.new_payout_node = NodeId::FromIndex(end.payout_node);
  ev.message = end.label + (at_floor && !end.live ? ", word 7 (NSHRINK)" : "") +
               ": STOP at T = " + Fmt(t1) + ": " + what;
  report->events.push_back(std::move(ev));
}

bool Payout::Mitosis(int index, double t, model::Model* model, model::State* state,
                     PayoutReport* report, std::string* why) {
  End& end = ends_[U(index)];
  const int e = end.payout_element;
  const int p = end.payout_node;
  const int r = e + end.increment;
  const int ne = model->element_count();
  if (r < 0 || r >= ne) {
    return Fail(why,
                end.label + ", word 6 (NGROW): " +
                    common::NotDeclared("element " + Num(r + 1) + " for growth", ne, "element"));
  }
  const int q = OtherEnd(*model, r, p);
  if (q < 0 || q == p) {
    return Fail(why, end.label + ", word 6 (NGROW): reserved " + ElementName(r) +
                         " does not join payout " + NodeName(p));
  }
  const double l0 = state->unstretched_lengths[e];
  if (!SplitElement(*model, ElementId::FromIndex(e), NodeId::FromIndex(p), ElementId::FromIndex(r),
                    NodeId::FromIndex(q), end.amaxl, state, why, end.last_rate,
                    end.last_rate_change)) {
    if (why != nullptr) *why = end.label + ": mitosis: " + *why;
    return false;
  }
  // Fixity: the node leaving the payout point gets back its interior codes (it became the
  // payout node by reel-in) or has its code-2 components freed; the entering node gets back
  // its codes from before it was retired, or keeps its own (7.1.11 note 2).
  std::array<Constraint, 3> codes{};
  if (End::Take(&end.interior_codes, p, &codes)) {
    SetCodes(state, p, codes);
  } else {
    for (int j = 0; j < 3; ++j) {
      Constraint& c = state->fixity[U(3 * p + j)];
      if (c == Constraint::kPayoutReserved) c = Constraint::kFree;
    }
  }
  if (End::Take(&end.retired_codes, q, &codes)) SetCodes(state, q, codes);

  PayoutEvent ev;
  ev.kind = PayoutEventKind::kMitosis;
  ev.end = index;
  ev.time = t;
  ev.old_payout_element = ElementId::FromIndex(e);
  ev.new_payout_element = ElementId::FromIndex(r);
  ev.old_payout_node = NodeId::FromIndex(p);
  ev.new_payout_node = NodeId::FromIndex(q);
  ev.node = NodeId::FromIndex(p);
  ev.element = ElementId::FromIndex(r);
  ev.message = end.label + ": MITOSIS at T = " + Fmt(t) + ": " + ElementName(r) +
               " enters with unstretched length " + Fmt(end.amaxl) + ", " + ElementName(e) +
               " keeps " + Fmt(l0 - end.amaxl) + "; " + NodeName(p) + " at the division point, " +
               NodeName(q) + " is the payout node";
  report->events.push_back(std::move(ev));

  end.chain.push_back({r, ChainEntry::kReserved, -1});
  end.payout_element = r;
  end.payout_node = q;
  end.entry_l0 = end.amaxl;
  --end.growth_available;
  ++end.mitoses;
  return true;
}

bool Payout::LiveGrowth(int index, double t, model::Model* model, model::State* state,
                        PayoutReport* report, std::string* why) {
  End& end = ends_[U(index)];
  const int e = end.payout_element;
  const int p = end.payout_node;
  const int b = OtherEnd(*model, e, p);
  if (b < 0 || b == p) {
    return Fail(why, end.label + ": growth: " + ElementName(e) + " does not end at " + NodeName(p));
  }
  PayoutEvent ev;
  int n = 0;
  int r = 0;
  if (!end.live_retired.empty()) {
    n = end.live_retired.back().first;
    r = end.live_retired.back().second;
    end.live_retired.pop_back();
    ev.kind = PayoutEventKind::kReuse;
  } else {
    NodeId node;
    ElementId element;
    if (!AppendNodeAndElement(model, state, ElementId::FromIndex(e), NodeId::FromIndex(p), &node,
                              &element, why)) {
      if (why != nullptr) *why = end.label + ": growth: " + *why;
      return false;
    }
    n = node.index();
    r = element.index();
    ev.kind = PayoutEventKind::kGrowth;
    ev.counts_changed = true;
  }
  const double l0 = state->unstretched_lengths[e];
  const double kept = l0 - end.amaxl;
  // Re-wire the old payout element to end at the new node; the new element (new node →
  // payout node) is the payout element.
  model::Element& old_element = model->elements[U(e)];
  for (NodeId& id : old_element.nodes) {
    if (id.index() == p) id = NodeId::FromIndex(n);
  }
  PlaceAtDivision(state, b, p, kept / l0, l0, end.last_rate, end.last_rate_change, n);
  SetCodes(state, n, kFreeCodes);
  state->unstretched_lengths[e] = kept;
  state->unstretched_lengths[r] = end.amaxl;
  state->active[U(r)] = true;
  state->tensions[r] = state->tensions[e];
  if (HasViscous(*state)) state->viscous_tensions[r] = state->viscous_tensions[e];

  ev.end = index;
  ev.time = t;
  ev.old_payout_element = ElementId::FromIndex(e);
  ev.new_payout_element = ElementId::FromIndex(r);
  ev.old_payout_node = ev.new_payout_node = NodeId::FromIndex(p);
  ev.node = NodeId::FromIndex(n);
  ev.element = ElementId::FromIndex(r);
  ev.message = end.label + ": " + (ev.kind == PayoutEventKind::kGrowth ? "GROWTH" : "REUSE") +
               " at T = " + Fmt(t) + ": " + ElementName(r) + " enters with unstretched length " +
               Fmt(end.amaxl) + ", " + ElementName(e) + " keeps " + Fmt(kept) + "; " + NodeName(n) +
               " at the division point, " + NodeName(p) + " is the payout node";
  report->events.push_back(std::move(ev));

  end.chain.push_back({r, ChainEntry::kLive, n});
  end.payout_element = r;
  end.entry_l0 = end.amaxl;
  ++end.mitoses;
  return true;
}

bool Payout::ReelIn(int index, double t, model::Model* model, model::State* state,
                    PayoutReport* report, std::string* why) {
  End& end = ends_[U(index)];
  const End::Link top = end.chain.back();
  const int e = top.element;
  const int f = end.chain[end.chain.size() - 2].element;
  const int p = end.payout_node;
  PayoutEvent ev;
  ev.kind = PayoutEventKind::kReelIn;
  ev.end = index;
  ev.time = t;
  ev.old_payout_element = ElementId::FromIndex(e);
  ev.new_payout_element = ElementId::FromIndex(f);
  ev.old_payout_node = NodeId::FromIndex(p);
  ev.element = ElementId::FromIndex(e);
  const double l0_e = state->unstretched_lengths[e];
  const double l0_f = state->unstretched_lengths[f];
  if (top.entry == ChainEntry::kLive) {
    // Reverse of live growth: the previous element is re-wired to the payout node, the
    // appended node and element are retired for reuse.
    const int n = top.node;
    model::Element& previous = model->elements[U(f)];
    for (NodeId& id : previous.nodes) {
      if (id.index() == n) id = NodeId::FromIndex(p);
    }
    state->unstretched_lengths[f] = l0_f + l0_e;
    state->unstretched_lengths[e] = 0.0;
    state->active[U(e)] = false;
    state->tensions[e] = 0.0;
    if (HasViscous(*state)) state->viscous_tensions[e] = 0.0;
    CopyNode(state, p, n);
    SetCodes(state, n, kHeld);
    end.live_retired.emplace_back(n, e);
    ev.new_payout_node = NodeId::FromIndex(p);
    ev.node = NodeId::FromIndex(n);
  } else {
    const int a = OtherEnd(*model, e, p);
    if (!MergeElement(*model, ElementId::FromIndex(e), NodeId::FromIndex(p),
                      ElementId::FromIndex(f), NodeId::FromIndex(a < 0 ? 0 : a), state, why)) {
      if (why != nullptr) *why = end.label + ": reel-in: " + *why;
      return false;
    }
    // Note 3: the reel-in node's codes pass to the new reel-in node (its own are kept for a
    // later mitosis); the old one returns to the reserve, held (codes kept for re-entry).
    end.interior_codes.push_back({a, CodesOf(*state, a)});
    end.retired_codes.push_back({p, CodesOf(*state, p)});
    SetCodes(state, a, CodesOf(*state, p));
    SetCodes(state, p, kHeld);
    end.payout_node = a;
    ++end.growth_available;
    end.exhausted_reported = false;
    ev.new_payout_node = NodeId::FromIndex(a);
    ev.node = NodeId::FromIndex(p);
  }
  ev.message = end.label + ": REEL-IN at T = " + Fmt(t) + ": " + ElementName(e) + " (" + Fmt(l0_e) +
               ") merges into " + ElementName(f) + " (now " + Fmt(l0_f + l0_e) + "); " +
               NodeName(ev.node.index()) + " returns to the reserve, " +
               NodeName(ev.new_payout_node.index()) + " is the payout node";
  report->events.push_back(std::move(ev));
  end.chain.pop_back();
  end.payout_element = f;
  end.entry_l0 = state->unstretched_lengths[f];
  ++end.reel_ins;
  return true;
}

}  // namespace seadyn::solve
