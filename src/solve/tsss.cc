#include "seadyn/solve/tsss.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "seadyn/solve/payout.h"
#include "seadyn/solve/sparse_solver.h"

namespace seadyn::solve {

namespace {

std::string Real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string Num(int n) { return std::to_string(n); }

/// A Newton correction that reduces DNORM by less than this factor is halved (as the iterated
/// Newmark of solve/stepper.cc).
constexpr double kSlowNewton = 0.7;
/// The singular-tangent damping ladder (SOLU note 1), as MNR's.
constexpr double kDampingLadder[] = {0.001, 0.1};
/// Divergence: RNORM above this multiple of its value at the start of the step.
constexpr double kDivergenceGrowth = 1e4;
/// Divergence: this many successive residual norm increases above |RERR|.
constexpr int kRepeatedIncreases = 4;

/// The end of element `e` (0-based) that is not node `n`, or −1 when `e` does not end at `n`.
int OtherNode(const model::Model& m, int e, int n) {
  const model::Element& el = m.elements[static_cast<std::size_t>(e)];
  const int a = el.nodes[0].index();
  const int b = el.nodes[1].index();
  if (a == n) return b;
  if (b == n) return a;
  return -1;
}

/// One MOVE component's motion through the run.
struct Motion {
  PrescribedComponent spec;  ///< spec.component: where the motion is now (payout moves it)
  int deck_component = 0;    ///< the component the MOVE record names
  double x = 0.0;            ///< position at the current time (L)
  double v = 0.0;            ///< code 3: the integrated velocity (L/T)
};

class TsssRun {
 public:
  TsssRun(const model::Model& model, const model::Subanalysis& sub, const StaticContext& context,
          model::State start)
      : input_model_(model), sub_(sub), context_(context), state_(std::move(start)) {
    label_ = sub.label.empty() ? std::string("TSSS subanalysis") : sub.label;
  }

  TsssResult Run() {
    if (!Setup()) return FailSetup();
    // The start frame.
    std::string why;
    problem_->SetKinematics(nullptr, t_);
    LoadFactors f;
    if (!problem_->TimeFactors(t_, &f, &why) || !problem_->Residual(f, x_, &r_, &why)) {
      Message(why);
      failed_ = true;
      return Finish();
    }
    AppendFrame(*problem_, t_, x_, r_, &result_.frames);
    last_output_ = t_;
    last_save_ = t_;
    Loop();
    return Finish();
  }

 private:
  void Message(std::string m) { result_.summary.messages.push_back(std::move(m)); }

  const model::Model& model() const { return own_model_ ? *own_model_ : input_model_; }

  bool Setup() {
    if (sub_.type != model::SaoType::kTsss) {
      Message(label_ + ": SolveTsss needs a TSSS subanalysis");
      return false;
    }
    if (!sub_.time) {
      Message(label_ + ": a TIME record is required (7.1.17)");
      return false;
    }
    const model::TimeControl& tr = *sub_.time;
    t_ = context_.continuation ? state_.time : tr.t0;
    tmax_ = tr.tmax;
    if (!std::isfinite(t_) || !std::isfinite(tmax_) || !(tmax_ > t_)) {
      Message(label_ + ", TIME record, word 3 (TMAX): TMAX = " + Real(tmax_) +
              " is not after the start time " + Real(t_));
      return false;
    }
    // DT ≤ 0: no stability limit to estimate from; DTOUT or a tenth of the run, times A.
    const double dtout = sub_.output.interval;
    if (!tr.dt.estimate) {
      dt_nominal_ = tr.dt.value;
    } else {
      dt_nominal_ = (dtout > 0.0 ? dtout : 0.1 * (tmax_ - t_)) * std::abs(tr.dt.value);
    }
    if (!(dt_nominal_ > 0.0) || !std::isfinite(dt_nominal_)) {
      Message(label_ + ", TIME record, word 2 (DT): the time step " + Real(dt_nominal_) +
              " is not positive");
      return false;
    }
    dt_ = dt_nominal_;
    options_ = StaticOptions::FromSubanalysis(sub_);
    if (sub_.method != model::SolutionMethod::kMnr) {
      Message(label_ + ", SOLU record, word 2 (SOPTN): TSSS solves each step by MNR (" +
              std::string(common::Keyword(sub_.method)) + " is not used)");
    }
    if (!sub_.payout_ends.empty()) own_model_ = std::make_unique<model::Model>(input_model_);
    StaticContext pctx = context_;
    pctx.start_load_factor = 0.0;
    Summary failure;
    problem_ = ForceModel::Create(model(), sub_, pctx, state_, &failure);
    if (!problem_) {
      for (std::string& m : failure.messages) Message(std::move(m));
      return false;
    }
    if (!sub_.payout_ends.empty()) {
      payout_ = Payout::Create(model(), sub_, pctx, state_, PayoutOptions{}, &failure);
      if (!payout_) {
        for (std::string& m : failure.messages) Message(std::move(m));
        return false;
      }
    }
    for (const PrescribedComponent& pc : problem_->prescribed()) {
      Motion mo;
      mo.spec = pc;
      mo.deck_component = pc.component;
      mo.x = state_.positions[pc.component];
      moves_.push_back(mo);
    }
    if (context_.continuation) {
      // The start State is at t_, part-way through the motions: a displacement's start-of-SAO
      // value is its position less F(t_)·AMP, an acceleration's velocity is AMP·∫ F from T.
      std::string why;
      for (Motion& mo : moves_) {
        physics::TimeFunctionValue f;
        if (mo.spec.motion == model::MotionCode::kDisplacement) {
          if (!problem_->PrescribedFunction(PrescribedIndex(mo), t_, &f, &why)) {
            Message(why);
            return false;
          }
          mo.spec.start = mo.x - f.value * mo.spec.amplitude;
        } else if (mo.spec.motion == model::MotionCode::kAcceleration && t_ > tr.t0) {
          constexpr int kPanels = 64;  // Simpson's rule, even count
          const double h = (t_ - tr.t0) / kPanels;
          double sum = 0.0;
          for (int k = 0; k <= kPanels; ++k) {
            if (!problem_->PrescribedFunction(PrescribedIndex(mo), tr.t0 + k * h, &f, &why)) {
              Message(why);
              return false;
            }
            sum += (k == 0 || k == kPanels ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * f.value;
          }
          mo.v = mo.spec.amplitude * sum * h / 3.0;
        }
      }
    }
    x_ = problem_->start_positions();
    for (const Motion& mo : moves_) x_[mo.spec.component] = mo.x;
    PrepareProblem();
    x_old_ = x_;
    return true;
  }

  /// Scratch sized for the current problem (again after a payout rebuild).
  void PrepareProblem() {
    const int nc = problem_->component_count();
    r_.resize(nc);
    rhs_.resize(nc);
    delta_.resize(nc);
    velocities_ = Eigen::VectorXd::Zero(nc);
    SparseMatrix k = problem_->MakeTangentMatrix();
    k_.swap(k);
    solver_ = std::make_unique<SparseSolver>();
    solver_->Analyze(k_);
  }

  TsssResult FailSetup() {
    result_.summary.status = SolveStatus::kFailed;
    result_.state = state_;
    Frame f;
    f.load_factor = state_.time;
    f.state = state_;
    result_.frames.push_back(std::move(f));
    return std::move(result_);
  }

  /// The MOVE components at time t1 from their values at t0 (see the file comment).
  bool AdvanceMotions(double t0, double t1, std::vector<Motion>* out, std::string* why) {
    const double h = t1 - t0;
    for (std::size_t i = 0; i < out->size(); ++i) {
      Motion& mo = (*out)[i];
      physics::TimeFunctionValue f0, fm, f1;
      if (!problem_->PrescribedFunction(PrescribedIndex(mo), t1, &f1, why)) return false;
      switch (mo.spec.motion) {
        case model::MotionCode::kNone:
        case model::MotionCode::kDisplacement:
          mo.x = mo.spec.start + f1.value * mo.spec.amplitude;
          break;
        case model::MotionCode::kVelocity:
        case model::MotionCode::kAcceleration: {
          if (!problem_->PrescribedFunction(PrescribedIndex(mo), t0, &f0, why) ||
              !problem_->PrescribedFunction(PrescribedIndex(mo), 0.5 * (t0 + t1), &fm, why)) {
            return false;
          }
          const double integral =
              mo.spec.amplitude * h / 6.0 * (f0.value + 4.0 * fm.value + f1.value);
          if (mo.spec.motion == model::MotionCode::kVelocity) {
            mo.x += integral;
          } else {
            const double v0 = mo.v;
            mo.v += integral;
            mo.x += 0.5 * h * (v0 + mo.v);
          }
          break;
        }
      }
    }
    return true;
  }

  /// The index of a motion's component in the current problem's prescribed() list.
  int PrescribedIndex(const Motion& mo) const {
    return problem_->prescribed_index(mo.spec.component);
  }

  bool FormTangent(const Eigen::VectorXd& x, double h, bool dummy) {
    std::string why;
    TangentOptions to;
    to.dummy_tensions = dummy;
    to.damping = damping_;
    for (;;) {
      if (!problem_->Tangent(1.0, x, to, &k_, &why)) {
        Message(why);
        return false;
      }
      // Drag damping C/Δt (the backward-Euler node velocities), its element blocks whole.
      problem_->AddDampingMatrix(1.0 / h, &k_);
      const FactorResult fr = solver_->Factorize(k_);
      if (fr.ok()) return true;
      Message(DecompositionFailedMessage(fr.component));
      double next = -1.0;
      for (double d : kDampingLadder) {
        if (d > damping_) {
          next = d;
          break;
        }
      }
      if (next < 0.0) {
        Message("SINGULAR EQUATIONS WITH NUMERICAL DAMPING FACTOR OF " + Real(damping_));
        return false;
      }
      damping_ = next;
      to.damping = damping_;
      Message("NEW DAMPING = " + Real(damping_));
    }
  }

  /// Residual at (t1, x) with the backward-Euler velocities from x_old_.
  bool Evaluate(double t1, double h, const Eigen::VectorXd& x, std::string* why) {
    for (int c = 0; c < x.size(); ++c) velocities_[c] = (x[c] - x_old_[c]) / h;
    problem_->SetKinematics(&velocities_, t1);
    LoadFactors f;
    if (!problem_->TimeFactors(t1, &f, why)) return false;
    return problem_->Residual(f, x, &r_, why);
  }

  double Rnorm() const {
    return ResidualNorm(problem_->dofs(), r_, options_.residual_norm, problem_->LastMaxTension(),
                        problem_->load_scale());
  }

  /// One step to t1 from the converged (t_, x_old_). Leaves the equilibrium in x_.
  bool Step(double t1, bool first) {
    std::string why;
    const double h = t1 - t_;
    std::vector<Motion> trial_moves = moves_;
    if (!AdvanceMotions(t_, t1, &trial_moves, &why)) {
      Message(why);
      return false;
    }
    x_ = x_old_;
    for (const Motion& mo : trial_moves) x_[mo.spec.component] = mo.x;
    if (!PredictPayout(t1, &trial_moves)) {
      payout_failed_ = true;  // a user TFUN or the rebuild: not cured by a shorter step
      return false;
    }
    problem_->ImposeLimits(&x_);
    if (!Evaluate(t1, h, x_, &why)) {
      Message(why);
      return false;
    }
    double rnorm = Rnorm();
    const double rnorm_start = rnorm;
    double dnorm = 0.0;
    int kount = 0;
    int increases = 0;
    int passes = 0;
    const int max_passes = 2 * static_cast<int>(problem_->model().limit_locations.size()) + 4;
    Eigen::VectorXd increment(x_.size());
    for (;;) {
      if (!FormTangent(x_, h, first)) return false;
      const DofMap& dofs = problem_->dofs();
      rhs_.setZero();
      for (int c : dofs.free_components()) rhs_[c] = r_[c];
      if (!solver_->Solve(rhs_, &delta_)) {
        Message("the solution of the tangent equations is not finite");
        return false;
      }
      for (int c : dofs.free_components()) x_[c] += delta_[c];
      const bool limit_change = problem_->ImposeLimits(&x_).any();
      ++kount;
      ++iterations_;
      const double prev_rnorm = rnorm;
      const double prev_dnorm = dnorm;
      // The residual and both norms at x_ (false, with the message, when not computable).
      auto evaluate_norms = [&]() {
        if (!Evaluate(t1, h, x_, &why)) {
          Message(why);
          return false;
        }
        increment = x_ - x_old_;
        rnorm = Rnorm();
        dnorm = DisplacementNorm(problem_->dofs(), delta_, increment, options_.displacement_norm);
        return true;
      };
      if (!evaluate_norms()) return false;
      if (kount >= 2 && !limit_change && std::isfinite(dnorm) && dnorm > kSlowNewton * prev_dnorm) {
        // A correction that hardly contracts (a 2-cycle: the new node of a mitosis between two
        // nearly straight elements, its lateral stiffness T/l small): take half of it.
        for (int c : problem_->dofs().free_components()) x_[c] -= 0.5 * delta_[c];
        delta_ *= 0.5;
        if (!evaluate_norms()) return false;
      }
      residual_ = rnorm;
      if (!std::isfinite(rnorm) || !std::isfinite(dnorm) || !x_.allFinite()) {
        NormMessage(prev_rnorm, prev_dnorm, rnorm, dnorm, kount);
        return false;
      }
      if (limit_change && ++passes <= max_passes) continue;
      if (rnorm <= options_.residual_tolerance && dnorm <= options_.displacement_tolerance) {
        if (!problem_->ReleaseLimits(r_).any() || ++passes > max_passes) {
          moves_ = std::move(trial_moves);
          return true;
        }
        continue;
      }
      if (rnorm > prev_rnorm && rnorm > options_.residual_tolerance) {
        ++increases;
      } else {
        increases = 0;
      }
      if (rnorm > kDivergenceGrowth * std::max(rnorm_start, options_.residual_tolerance) ||
          increases >= kRepeatedIncreases || kount >= options_.iteration_limit) {
        NormMessage(prev_rnorm, prev_dnorm, rnorm, dnorm, kount);
        return false;
      }
    }
  }

  void NormMessage(double r0, double d0, double r1, double d1, int kount) {
    Message("LAST TWO RESIDUAL AND DISPLACEMENT NORMS " + Real(r0) + " " + Real(d0) + " " +
            Real(r1) + " " + Real(d1) + " KOUNT = " + Num(kount));
  }

  /// Whether every node of the part of the line that hangs from payout node `p` through its
  /// payout element's inner node `b` (the nodes reached from `b` by active elements without
  /// passing `p`) is a plain node free in all three components (no code 1-3, no MOVE, not
  /// held by a limit, no body pair or slave): the line below the payout point is carried by
  /// the payout element alone. Fills `nodes` with that part (empty when it is not).
  bool HangingPart(const model::Model& m, const model::State& s, const std::vector<Motion>& moves,
                   int b, int p, std::vector<int>* nodes) const {
    nodes->clear();
    const int nn = m.node_count();
    if (b < 0 || b >= nn || b == p) return false;
    std::vector<char> prescribed(static_cast<std::size_t>(nn), 0);
    for (const Motion& mo : moves) prescribed[static_cast<std::size_t>(mo.spec.component / 3)] = 1;
    std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(nn));
    for (int e = 0; e < m.element_count(); ++e) {
      if (!s.active[static_cast<std::size_t>(e)]) continue;
      const model::Element& el = m.elements[static_cast<std::size_t>(e)];
      adjacent[static_cast<std::size_t>(el.nodes[0].index())].push_back(el.nodes[1].index());
      adjacent[static_cast<std::size_t>(el.nodes[1].index())].push_back(el.nodes[0].index());
    }
    std::vector<char> seen(static_cast<std::size_t>(nn), 0);
    seen[static_cast<std::size_t>(b)] = 1;
    nodes->push_back(b);
    bool left_payout_element = false;  // b's one link to p is the payout element itself
    for (std::size_t k = 0; k < nodes->size(); ++k) {
      const int n = (*nodes)[k];
      const auto un = static_cast<std::size_t>(n);
      bool free = m.nodes[un].role == model::NodeRole::kPoint && !prescribed[un];
      for (int j = 0; j < 3 && free; ++j) {
        free = s.fixity[static_cast<std::size_t>(3 * n + j)] == model::Constraint::kFree;
      }
      if (!free) {
        nodes->clear();
        return false;
      }
      for (int q : adjacent[un]) {
        if (q == p) {
          // A second path to the payout point (a loop): not a hanging part.
          if (n != b || left_payout_element) {
            nodes->clear();
            return false;
          }
          left_payout_element = true;
          continue;
        }
        if (!seen[static_cast<std::size_t>(q)]) {
          seen[static_cast<std::size_t>(q)] = 1;
          nodes->push_back(q);
        }
      }
    }
    return true;
  }

  /// Moves the hanging part below payout node `p` (HangingPart through `b`) rigidly by the
  /// distance `along` in the direction `direction` (the payout element's chord p → b) in
  /// `s`'s positions. False (nothing moved) when that part is supported elsewhere or the
  /// chord has no length.
  bool CarryLine(const model::Model& m, model::State* s, const std::vector<Motion>& moves, int b,
                 int p, double along, const Eigen::Vector3d& direction) const {
    if (along == 0.0) return true;
    std::vector<int> part;
    if (!HangingPart(m, *s, moves, b, p, &part)) return false;
    const double norm = direction.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    const Eigen::Vector3d d = (along / norm) * direction;
    for (int n : part) s->positions.segment<3>(3 * n) += d;
    return true;
  }

  /// The payout part of a step to t1, before its Newton iteration (each TSSS step is a LIVE
  /// solution from the previous state with the new unstretched lengths, the moved nodes and
  /// the loads at t1). The predictor, from the converged state at t_ (x_ holds it with the
  /// MOVE components at t1):
  ///  1. Each end's payout element gets its length at t1 (Payout::PreviewLength) and the part
  ///     of the line hanging from it (HangingPart: everything below the payout element's inner
  ///     node, carried by the payout element alone) is moved rigidly away from the payout
  ///     point along the payout element by Δl0·(l/l0), Δl0 the line length paid out over the
  ///     step (negative: reel-in, towards the payout point) and l/l0 the payout element's
  ///     stretch at t_: the payout element keeps its strain (its tension), every other element
  ///     its length. Without it a step paying out more than the payout element's stretch
  ///     (l − l0) starts from a slack payout element with everything below it unsupported, and
  ///     the tangent is singular (EQUATION DECOMPOSITION FAILED). A part that is supported
  ///     elsewhere (a node with a code 1-3, a MOVE, a limit, a body pair or slave: an anchored
  ///     line) is not moved: its own supports carry it while the payout element goes slack.
  ///  2. Payout::Advance then performs the events due at t1 on this predicted configuration
  ///     (before the iteration, so that every output frame is the equilibrium of the topology
  ///     it shows): a mitosis places the new node on the taut, carried payout element's
  ///     chord; a reel-in merge puts the inner node at the payout point (7.1.11 note 3).
  ///  3. When the line length Advance changed differs from step 1's (a reel-in merged past the
  ///     payout element's own length, or stopped at the minimum element length), the part
  ///     hanging from the payout element now is moved by the difference, the same way.
  ///  4. The backward-Euler velocities (drag) take the nodes that changed place as material
  ///     points: the node at a division point from the material point of the old payout
  ///     element at t_ at the same unstretched distance from its inner node (the payout point
  ///     when that material was still on the winch), the new payout node from the payout
  ///     point, a reel-in node from the payout point.
  /// A topology change rebuilds the ForceModel on a copy of the model; the Payout's own
  /// state is snapshotted. A step that fails undoes all of it (UndoPayoutStep) before it is
  /// halved; CommitPayoutStep keeps it once the step converged.
  bool PredictPayout(double t1, std::vector<Motion>* moves) {
    step_rebuilt_ = false;
    step_counts_changed_ = false;
    pending_messages_.clear();
    if (!payout_) return true;
    std::string why;
    snapshot_ = payout_->Save();
    x_old_saved_ = x_old_;
    predicting_ = true;
    const model::Model& m = model();
    model::State s = problem_->MakeState(t_, x_);
    const int ends = payout_->end_count();
    payout_l0_.assign(static_cast<std::size_t>(ends), 0.0);
    for (int i = 0; i < ends; ++i) {
      const int e = payout_->status(i).payout_element.index();
      payout_l0_[static_cast<std::size_t>(i)] = s.unstretched_lengths[e];
    }
    std::vector<double> stretch(static_cast<std::size_t>(ends), 1.0);
    std::vector<double> carried(static_cast<std::size_t>(ends), 0.0);
    std::vector<double> paid(static_cast<std::size_t>(ends), 0.0);
    for (int i = 0; i < ends; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const PayoutEndStatus st = payout_->status(i);
      const int e = st.payout_element.index();
      const int p = st.payout_node.index();
      paid[ui] = st.paid_out;
      double l0 = 0.0;
      double change = 0.0;
      if (!payout_->PreviewLength(i, t_, t1, s, &l0, &why, &change)) {
        Message(why);
        return false;
      }
      const int b = OtherNode(m, e, p);
      if (b < 0) continue;
      const Eigen::Vector3d chord = x_old_.segment<3>(3 * b) - x_old_.segment<3>(3 * p);
      if (payout_l0_[ui] > 0.0 && chord.norm() > 0.0) stretch[ui] = chord.norm() / payout_l0_[ui];
      if (CarryLine(m, &s, *moves, b, p, change * stretch[ui], chord)) carried[ui] = change;
    }
    trial_model_ = std::make_unique<model::Model>(m);
    PayoutReport report;
    if (!payout_->Advance(t_, t1, trial_model_.get(), &s, &report, &why)) {
      Message(why);
      return false;
    }
    for (const PayoutEvent& ev : report.events) pending_messages_.push_back(ev.message);
    // A MOVE of the payout node passes to the new payout node.
    for (const PayoutEvent& ev : report.events) {
      if (ev.old_payout_node == ev.new_payout_node) continue;
      for (Motion& mo : *moves) {
        if (mo.spec.component / 3 == ev.old_payout_node.index()) {
          mo.spec.component = 3 * ev.new_payout_node.index() + mo.spec.component % 3;
        }
      }
    }
    // 3. The rest of the line length change (reel-in merges, the minimum length).
    for (int i = 0; i < ends; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const PayoutEndStatus st = payout_->status(i);
      const double rest = (st.paid_out - paid[ui]) - carried[ui];
      if (rest == 0.0) continue;
      const int p = st.payout_node.index();
      const int b = OtherNode(*trial_model_, st.payout_element.index(), p);
      if (b < 0) continue;
      const Eigen::Vector3d chord = s.positions.segment<3>(3 * b) - s.positions.segment<3>(3 * p);
      CarryLine(*trial_model_, &s, *moves, b, p, rest * stretch[ui], chord);
    }
    if (!report.topology_changed()) {
      trial_model_.reset();
      for (int i = 0; i < ends; ++i) {
        const int e = payout_->status(i).payout_element.index();
        problem_->SetUnstretchedLength(e, s.unstretched_lengths[e]);
      }
      x_ = s.positions;
      return true;
    }
    // 4. The nodes that changed place, as material points (for the drag velocities).
    if (x_old_.size() < s.positions.size()) {
      const Eigen::Index n0 = x_old_.size();
      x_old_.conservativeResize(s.positions.size());
      x_old_.tail(s.positions.size() - n0) = s.positions.tail(s.positions.size() - n0);
    }
    for (const PayoutEvent& ev : report.events) {
      const int po = ev.old_payout_node.index();
      const int pn = ev.new_payout_node.index();
      const Eigen::Vector3d winch = x_old_.segment<3>(3 * po);
      switch (ev.kind) {
        case PayoutEventKind::kMitosis:
        case PayoutEventKind::kGrowth:
        case PayoutEventKind::kReuse: {
          const int n = ev.node.index();
          const int e = ev.old_payout_element.index();
          const int b = OtherNode(*trial_model_, e, n);
          const double l0_old = payout_l0_[static_cast<std::size_t>(ev.end)];
          const double frac = l0_old > 0.0 ? std::min(s.unstretched_lengths[e] / l0_old, 1.0) : 1.0;
          if (b >= 0) {
            const Eigen::Vector3d xb = x_old_.segment<3>(3 * b);
            x_old_.segment<3>(3 * n) = xb + frac * (winch - xb);
          }
          if (pn != n) x_old_.segment<3>(3 * pn) = winch;
          break;
        }
        case PayoutEventKind::kReelIn:
          x_old_.segment<3>(3 * pn) = winch;
          x_old_.segment<3>(3 * ev.node.index()) = s.positions.segment<3>(3 * ev.node.index());
          break;
        default:
          break;
      }
    }
    // Rebuild on the changed model (MOVE components keep their start-of-SAO values).
    StaticContext pctx = context_;
    pctx.start_load_factor = 0.0;
    Summary failure;
    backup_problem_.emplace(std::move(*problem_));
    problem_.reset();
    step_rebuilt_ = true;
    step_counts_changed_ = report.counts_changed();
    problem_ = ForceModel::Create(*trial_model_, sub_, pctx, s, &failure);
    if (!problem_) {
      for (std::string& msg : failure.messages) Message(std::move(msg));
      return false;
    }
    for (const Motion& mo : *moves) {
      if (mo.spec.component != mo.deck_component) {
        problem_->MovePrescribed(mo.deck_component / 3, mo.spec.component / 3);
      }
    }
    x_ = s.positions;
    for (const Motion& mo : *moves) x_[mo.spec.component] = mo.x;
    PrepareProblem();
    return true;
  }

  /// Undoes PredictPayout (a failed step): the Payout's state, the problem, the lengths and the
  /// velocities' reference positions.
  void UndoPayoutStep() {
    pending_messages_.clear();
    if (!payout_ || !predicting_) return;
    predicting_ = false;
    payout_->Restore(snapshot_);
    if (step_rebuilt_) {
      problem_.reset();
      if (backup_problem_) {
        problem_.emplace(std::move(*backup_problem_));
        backup_problem_.reset();
      }
      PrepareProblem();
    } else if (payout_l0_.size() == static_cast<std::size_t>(payout_->end_count())) {
      for (int i = 0; i < payout_->end_count(); ++i) {
        problem_->SetUnstretchedLength(payout_->status(i).payout_element.index(),
                                       payout_l0_[static_cast<std::size_t>(i)]);
      }
    }
    x_old_ = x_old_saved_;
    trial_model_.reset();
    step_rebuilt_ = false;
  }

  /// Keeps PredictPayout's changes once the step converged: the event messages, the changed
  /// model.
  void CommitPayoutStep() {
    if (!payout_) return;
    predicting_ = false;
    for (std::string& msg : pending_messages_) Message(std::move(msg));
    pending_messages_.clear();
    if (step_rebuilt_) {
      backup_problem_.reset();
      own_model_.swap(trial_model_);  // the problem refers to the model object, not the pointer
      topology_changed_ = true;
      if (step_counts_changed_) grown_ = true;
    }
    trial_model_.reset();
    step_rebuilt_ = false;
  }

  void Loop() {
    damping_ = options_.numerical_damping;
    int reductions = 0;
    int good = 0;
    bool first = !context_.continuation;
    const double dtout = sub_.output.interval;
    const int nipr = sub_.output.print_steps;
    const double dtrsrt = sub_.save.interval;
    while (t_ < tmax_) {
      double t1 = std::min(t_ + dt_, tmax_);
      if (tmax_ - t1 < 1e-9 * dt_) t1 = tmax_;
      problem_->SaveLimits();
      if (Step(t1, first)) {
        CommitPayoutStep();
        t_ = t1;
        x_old_ = x_;
        ++result_.steps;
        first = false;
        reductions = 0;
        damping_ = options_.numerical_damping;
        const bool at_end = t_ >= tmax_;
        if (!at_end) {
          bool due = false;
          if (dtout > 0.0) {
            due = t_ >= last_output_ + dtout * (1.0 - 1e-9);
          } else if (nipr > 0) {
            due = result_.steps % nipr == 0;
          }
          if (due) {
            AppendFrame(*problem_, t_, x_, r_, &result_.frames);
            last_output_ = t_;
          }
          if (dtrsrt > 0.0 && t_ >= last_save_ + dtrsrt * (1.0 - 1e-9)) {
            result_.restart_points.push_back(problem_->MakeState(t_, x_));
            last_save_ = t_;
          }
        }
        if (dt_ < dt_nominal_ * (1.0 - 1e-12) &&
            ++good >= std::max(options_.good_steps_before_growth, 1) &&
            options_.step_growth == StepGrowth::kAfterGoodSteps) {
          dt_ = std::min(2.0 * dt_, dt_nominal_);
          good = 0;
          Message("NEW STEP SIZE = " + Real(dt_));
        }
        continue;
      }
      UndoPayoutStep();
      problem_->RestoreLimits();
      x_ = x_old_;
      if (payout_failed_) {
        failed_ = true;
        return;
      }
      if (reductions >= options_.divergence_trials) {
        Message("DIVERGENCE ON STEP " + Num(result_.steps + 1) + " AT T = " + Real(t1));
        failed_ = true;
        return;
      }
      ++reductions;
      good = 0;
      dt_ *= 0.5;
      Message("STEP SIZE REDUCED TO " + Real(dt_) + " AT T = " + Real(t_));
    }
  }

  TsssResult Finish() {
    Summary& s = result_.summary;
    s.iterations = iterations_;
    s.residual = std::isfinite(residual_) ? residual_ : 0.0;
    s.status = failed_ ? SolveStatus::kFailed : SolveStatus::kCompleted;
    std::string why;
    problem_->SetKinematics(nullptr, t_);
    LoadFactors f;
    if (!x_old_.allFinite() || !problem_->TimeFactors(t_, &f, &why) ||
        !problem_->Residual(f, x_old_, &r_, &why)) {
      Message(why.empty() ? std::string("the final state is not finite") : why);
      s.status = SolveStatus::kFailed;
      r_.setZero();
      x_old_ = problem_->start_positions();
    }
    AppendFrame(*problem_, t_, x_old_, r_, &result_.frames);
    result_.state = result_.frames.back().state;
    if (sub_.save.mode != model::SaveMode::kNone) {
      if (result_.restart_points.empty() || result_.restart_points.back().time != t_) {
        result_.restart_points.push_back(result_.state);
      }
    }
    if (topology_changed_ && own_model_) result_.grown_model = *own_model_;
    return std::move(result_);
  }

  const model::Model& input_model_;
  const model::Subanalysis& sub_;
  const StaticContext& context_;
  model::State state_;
  std::string label_;
  // The model as changed by payout (PAYO only); the problem refers to the object, so the
  // pointers are swapped, never the models.
  std::unique_ptr<model::Model> own_model_;
  std::unique_ptr<model::Model> trial_model_;  // PredictPayout's copy for the step's events
  std::optional<ForceModel> problem_;
  std::optional<ForceModel> backup_problem_;  // the problem at t_ while a rebuilt one is tried
  std::optional<Payout> payout_;
  Payout::Snapshot snapshot_;                  // the Payout at t_ (PredictPayout)
  std::vector<std::string> pending_messages_;  // the step's event messages, kept on success
  std::vector<Motion> moves_;
  std::vector<double> payout_l0_;  // the payout elements' lengths at t_ (PredictPayout)
  bool step_rebuilt_ = false;
  bool step_counts_changed_ = false;
  bool payout_failed_ = false;
  bool predicting_ = false;  // PredictPayout's changes are in place (not committed or undone)
  StaticOptions options_;
  TsssResult result_;
  SparseMatrix k_;
  std::unique_ptr<SparseSolver> solver_;
  Eigen::VectorXd x_, x_old_, x_old_saved_, r_, rhs_, delta_, velocities_;
  double t_ = 0.0;
  double tmax_ = 0.0;
  double dt_ = 0.0;
  double dt_nominal_ = 0.0;
  double damping_ = 0.0;
  double residual_ = 0.0;
  double last_output_ = 0.0;
  double last_save_ = 0.0;
  int iterations_ = 0;
  bool failed_ = false;
  bool grown_ = false;
  bool topology_changed_ = false;
};

}  // namespace

TsssResult SolveTsss(const model::Model& model, const model::Subanalysis& sub,
                     const StaticContext& context, model::State start) {
  TsssRun run(model, sub, context, std::move(start));
  return run.Run();
}

}  // namespace seadyn::solve
