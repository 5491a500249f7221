#include "seadyn/solve/stepper.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "seadyn/deck/record_reader.h"
#include "seadyn/physics/time_function.h"
#include "seadyn/physics/user_models.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/payout.h"
#include "seadyn/solve/sparse_solver.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::solve {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

/// Numbers in messages: up to 6 significant digits, as the static solvers.
std::string Real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
std::string Num(int n) { return std::to_string(n); }

/// deck::WordError when there is somewhere to report to.
void ReportWord(deck::Diagnostics* diags, const deck::RawRecord& record, std::string_view label,
                int word, std::string_view name, const std::string& what) {
  if (diags != nullptr) deck::WordError(diags, record, label, word, name, what);
}

/// Section 10.3 divergence thresholds: (b) DNORM, (d) largest displacement increment.
constexpr double kDivergeNorm = 1e12;
constexpr double kDivergeIncrement = 1e10;
/// (c): this many successive DNORM increases.
constexpr int kIncreases = 3;
/// A remaining interval within this fraction of Δt is taken as a whole step.
constexpr double kWholeStep = 1e-9;
/// DIM's estimate: the corrector's contraction β h² ω² + γ h ζ at most this, and the step at
/// most this fraction of the Newmark stability limit.
constexpr double kContraction = 0.5;
constexpr double kStabilityFraction = 0.9;
/// Iterated Newmark: a correction that reduces DNORM by less than this factor is halved.
constexpr double kSlowNewton = 0.7;
/// Newmark's DT estimate (unconditionally stable methods): this multiple of DIM's.
constexpr double kImplicitEstimateFactor = 20.0;

/// Position of entry (row, col), row ≥ col, in the value array of a compressed lower-triangle
/// matrix, or −1.
int Slot(const SparseMatrix& k, int row, int col) {
  const int* inner = k.innerIndexPtr();
  const int* b = inner + k.outerIndexPtr()[col];
  const int* e = inner + k.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(b, e, row);
  return (it != e && *it == row) ? static_cast<int>(it - inner) : -1;
}

/// y = K v for a symmetric K stored as its lower triangle. No allocation.
void SymmetricProduct(const SparseMatrix& k, const VectorXd& v, VectorXd* y) {
  y->setZero();
  for (int col = 0; col < k.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(k, col); it; ++it) {
      const int row = static_cast<int>(it.row());
      (*y)[row] += it.value() * v[col];
      if (row != col) (*y)[col] += it.value() * v[row];
    }
  }
}

/// Σ_j |K_ij| over the free j, for the free i (Gershgorin), into `sums` (3NN).
void FreeAbsRowSums(const SparseMatrix& k, const DofMap& dofs, VectorXd* sums) {
  sums->setZero();
  for (int col = 0; col < k.outerSize(); ++col) {
    if (!dofs.is_free(col)) continue;
    for (SparseMatrix::InnerIterator it(k, col); it; ++it) {
      const int row = static_cast<int>(it.row());
      if (!dofs.is_free(row)) continue;
      (*sums)[row] += std::abs(it.value());
      if (row != col) (*sums)[col] += std::abs(it.value());
    }
  }
}

/// Quintic Hermite interpolation on [0, 1] of (p0, v0, a0) → (p1, v1, a1) over a duration T,
/// at s = τ/T: position, velocity and acceleration.
void Quintic(double p0, double v0, double a0, double p1, double v1, double a1, double duration,
             double s, double* p, double* v, double* a) {
  const double T = duration;
  // Coefficients of p(τ) = Σ c_k τ^k.
  const double c0 = p0, c1 = v0, c2 = 0.5 * a0;
  const double d = p1 - (c0 + c1 * T + c2 * T * T);
  const double dv = v1 - (c1 + 2 * c2 * T);
  const double da = a1 - 2 * c2;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const double c3 = (10 * d - 4 * dv * T + 0.5 * da * T2) / T3;
  const double c4 = (-15 * d + 7 * dv * T - da * T2) / T4;
  const double c5 = (6 * d - 3 * dv * T + 0.5 * da * T2) / T5;
  const double t = s * T;
  *p = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * c5))));
  *v = c1 + t * (2 * c2 + t * (3 * c3 + t * (4 * c4 + t * 5 * c5)));
  *a = 2 * c2 + t * (6 * c3 + t * (12 * c4 + t * 20 * c5));
}

}  // namespace

std::string_view ToString(DynamicMethod method) {
  switch (method) {
    case DynamicMethod::kDim:
      return "DIM";
    case DynamicMethod::kNewmarkRfb:
      return "RFB";
    case DynamicMethod::kNewmarkIterated:
      return "NEWMARK";
  }
  return "DIM";
}

DynamicOptions DynamicOptions::FromSao(const deck::Sao& sao) {
  DynamicOptions o;
  o.method = DynamicMethod::kDim;
  if (sao.time) {
    const deck::TimeRecord& t = *sao.time;
    o.dt = t.dt.estimate ? 0.0 : t.dt.value;
    o.dt_scale = t.dt.estimate ? t.dt.value : 1.0;
    if (t.dtu) {
      o.dtu = t.dtu->estimate ? 0.0 : t.dtu->value;
      o.dtu_scale = t.dtu->estimate ? t.dtu->value : 0.0;
    }
    o.t0 = t.t0;
    o.tmax = t.tmax;
    o.alpha = t.alpha;
    o.beta = t.beta;
    o.gamma = t.gamma;
    o.beta_given = t.raw.Find(7) != nullptr;
  } else {
    o.beta = 1.0 / 12.0;
  }
  if (sao.solu) {
    const deck::SoluRecord& s = *sao.solu;
    o.derr = s.derr;
    o.rerr = s.rerr;
    o.dalpha = s.dalpha.value_or(0.0);
    o.dbeta = s.dbeta.value_or(0.0);
    o.jmpdt = s.jmpdt;
    o.lmiter = s.lmiter;
    o.konvrt = s.konvrt;
    if (sao.method == deck::SolutionMethod::kRfb) {
      o.method = DynamicMethod::kNewmarkRfb;
      if (s.raw.Find(13) != nullptr && s.lmiter > 1) o.method = DynamicMethod::kNewmarkIterated;
    }
  }
  return o.WithMethod(o.method);
}

DynamicOptions DynamicOptions::WithMethod(DynamicMethod m) const {
  DynamicOptions o = *this;
  o.method = m;
  if (!beta_given) o.beta = m == DynamicMethod::kNewmarkIterated ? 0.25 : 1.0 / 12.0;
  return o;
}

bool DynamicOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(beta > 0.0 && beta <= 0.5)) return fail("BETNEW must be in (0, 0.5], got " + Real(beta));
  if (!(gamma >= 0.5 && gamma <= 1.0))
    return fail("GAMNEW must be in [0.5, 1], got " + Real(gamma));
  if (!(alpha >= -1.0 / 3.0 - 1e-12 && alpha <= 0.0)) {
    return fail("ALPNEW must be in [-1/3, 0], got " + Real(alpha));
  }
  if (!std::isfinite(dt) || !std::isfinite(dt_scale) || dt_scale <= 0.0) {
    return fail("DT must be finite (and -A with A > 0), got " + Real(dt > 0 ? dt : -dt_scale));
  }
  if (lmiter < 1) return fail("LMITER must be at least 1, got " + Num(lmiter));
  if (konvrt < 0) return fail("KONVRT must not be negative, got " + Num(konvrt));
  if (!(derr != 0.0 && std::isfinite(derr))) return fail("DERR must not be 0, got " + Real(derr));
  if (!(rerr != 0.0 && std::isfinite(rerr))) return fail("RERR must not be 0, got " + Real(rerr));
  return true;
}

// ---------------------------------------------------------------------------------------------

struct Stepper::Impl {
  // Owned copies (stable addresses: the ForceModel keeps pointers to them).
  std::unique_ptr<model::Model> model;
  std::unique_ptr<deck::Sao> sao;
  DynamicOptions options;
  std::string label;
  const physics::UserModels* user_models = nullptr;
  std::unique_ptr<physics::UserModelEvaluator> user;
  std::optional<ForceModel> problem;

  int n = 0;   // 3NN
  int ne = 0;  // NE
  NodalMass mass;
  std::vector<Matrix3d> mass_inverse;  // per node (zero rows where a component has no mass)
  bool block_mass = false;

  // Element geometry and damping data.
  struct ElementInfo {
    int a = 0, b = 0;
    bool straight = true;
    physics::Compression compression = physics::Compression::kTensionOnly;
    const physics::MaterialLaw* law = nullptr;
    double ca1 = 0.0, ea1 = 0.0;
    // Slots in the tangent's value array.
    std::array<int, 6> da{};
    std::array<int, 6> db{};
    std::array<int, 9> off{};  // rows of the higher node, columns of the lower
    bool a_high = false;
  };
  std::vector<ElementInfo> elements;
  bool any_damping = false;
  std::vector<std::array<int, 6>> node_slots;  // lower triangle of each node's diagonal block
  std::vector<int> diag_slot;

  // Per-element damping results of the last Forces call.
  VectorXd damp_coef;   // NE: Kelvin CA1/l0 (per unit l̇, F T/L)
  VectorXd damp_stiff;  // NE: Reid-NOAA dT_v/dl (F/L)
  std::vector<Vector3d> damp_dir;
  VectorXd damp_tension;  // NE: the damping force added to each element's tension
  VectorXd visc_start;    // NE: Maxwell tensions at the step's start
  VectorXd visc;          // NE: at the current iterate
  VectorXd length_start;  // NE: element lengths at the step's start

  // Vectors (3NN).
  VectorXd x0, v0, a0, xt, vt, x, v, a, a_new, f, f_prev, g, rhs, delta, kv, sums, elem_force, rmod;
  std::vector<bool> free_before;
  std::vector<double> relfac;  // per component: RELFAC of the limit at its node (1 otherwise)
  SparseMatrix k, keff;
  bool k_valid = false;
  std::unique_ptr<SparseSolver> solver;
  bool factorized = false;
  double factor_h = 0.0;
  double next_update = -std::numeric_limits<double>::infinity();

  // Prescribed motion (SAO MOVE) and live motion.
  struct Live {
    int node = 0;  // 0-based
    Vector3d p0 = Vector3d::Zero(), v0 = Vector3d::Zero(), a0 = Vector3d::Zero();
    Vector3d p1 = Vector3d::Zero(), v1 = Vector3d::Zero(), a1 = Vector3d::Zero();
  };
  std::vector<Live> live;
  std::vector<int> live_index;  // NN: into live, −1
  double live_t0 = 0.0, live_t1 = 0.0;
  bool live_active = false;

  // SBUO.
  struct Sbuo {
    int component = 0;
    deck::MotionCode motion = deck::MotionCode::kDisplacement;
    int time_function = -1;
    double amplitude = 0.0;
    double coordinate = 0.0;  // the limit's CORDLM
    double up = 1.0;          // +1 when the axis points up
  };
  std::vector<Sbuo> sbuo;

  // Flow override.
  std::optional<Vector3d> flow;
  std::vector<std::pair<double, double>> profile;
  bool override_set = false;
  double surface_height = 0.0;

  // Step control.
  double dt = 0.0, dt_limit = 0.0;
  int good_steps = 0, steps = 0;
  double length_ref = 1.0;
  double accel_floor = 0.0;

  std::string why;
  std::size_t sao_moves = 0;  // MOVE records of the SAO itself (live ones are appended)
  std::vector<model::BodyLocation> mass_only_bodies;  // IMPA IOPT 0: mass, no loads
  VectorXd origins;  // 3NN: MOVE code 1 origins (State::move_origins)
  std::optional<Payout> payout;
  PayoutReport payout_report;
  std::vector<double> live_rates;  // StepInputs::payout_rate of the current AdvanceTo
  // The payout elements' lengths at the step's start (per end) and the state there: a step is
  // solved with the lengths at its end (PreviewPayout), Advance then starts from these.
  std::vector<double> payout_start_l0;
  const model::State* step_state = nullptr;
  bool PreviewPayout(double t0, double t1);
  void UndoPreview();
  bool AdvancePayout(double t0, double t1, model::State* state, StepReport* report);

  bool Rebuild(const model::State& state, const DynamicContext& context, Summary* failure);
  bool Setup(const model::State& start, const DynamicContext& context, Summary* failure);
  void BuildSlots();
  bool ComputeMass(const model::State& state, std::string* why);
  bool Forces(double t, double h, const VectorXd& xs, const VectorXd& vs, VectorXd* out,
              bool rayleigh_k);
  void SetPrescribed(double t1, double h);
  bool EstimateAt(const model::State& state, double* est);
  bool StartAccelerations(model::State* state);
  enum class Outcome { kConverged, kDiverged, kFailed };
  Outcome TryStep(double h, double t0, int step_number, StepReport* report, double* n1, double* n2,
                  int* kount);
  Outcome TryDim(double h, double t1, StepReport* report, double* n1, double* n2, int* kount);
  Outcome TryNewmark(double h, double t1, StepReport* report, double* n1, double* n2, int* kount);
  bool AssembleEffective(double h);
  double DNorm(const VectorXd& corr) const;
  void ApplyMinv(const VectorXd& force, VectorXd* acc) const;
  void Accept(double t1, model::State* state);
  StepReport StepImpl(model::State* state, double max_dt);
  void FlowAt(const Vector3d& p, Vector3d* u) const;
};

void Stepper::Impl::BuildSlots() {
  const int nn = model->node_count();
  node_slots.assign(static_cast<std::size_t>(nn), {});
  diag_slot.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < nn; ++i) {
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) node_slots[i][q++] = Slot(k, 3 * i + r, 3 * i + c);
    }
    for (int r = 0; r < 3; ++r) diag_slot[3 * i + r] = Slot(k, 3 * i + r, 3 * i + r);
  }
  for (ElementInfo& e : elements) {
    if (e.a == e.b) continue;
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) {
        e.da[q] = Slot(k, 3 * e.a + r, 3 * e.a + c);
        e.db[q] = Slot(k, 3 * e.b + r, 3 * e.b + c);
        ++q;
      }
    }
    e.a_high = e.a > e.b;
    const int hi = std::max(e.a, e.b), lo = std::min(e.a, e.b);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) e.off[3 * r + c] = Slot(k, 3 * hi + r, 3 * lo + c);
    }
  }
}

bool Stepper::Impl::ComputeMass(const model::State& state, std::string* msg) {
  if (mass_only_bodies.empty()) {
    mass = ComputeNodalMass(*model, state, options.mass);
  } else {
    model::Model with = *model;
    for (const model::BodyLocation& b : mass_only_bodies) with.body_locations.push_back(b);
    mass = ComputeNodalMass(with, state, options.mass);
  }
  if (mass.node_count() != model->node_count()) {
    *msg = "the state does not match the model";
    return false;
  }
  const int nn = model->node_count();
  mass_inverse.assign(static_cast<std::size_t>(nn), Matrix3d::Zero());
  block_mass = options.mass.kind != MassMatrixKind::kLumpedDiagonal;
  for (int i = 0; i < nn; ++i) {
    const Matrix3d& b = mass.blocks[static_cast<std::size_t>(i)];
    if (block_mass) {
      if (std::abs(b.determinant()) > 0.0) mass_inverse[i] = b.inverse();
    } else {
      for (int j = 0; j < 3; ++j) mass_inverse[i](j, j) = b(j, j) > 0.0 ? 1.0 / b(j, j) : 0.0;
    }
  }
  return true;
}

void Stepper::Impl::ApplyMinv(const VectorXd& force, VectorXd* acc) const {
  const DofMap& dofs = problem->dofs();
  if (!block_mass) {
    for (int c : dofs.free_components()) (*acc)[c] = mass_inverse[c / 3](c % 3, c % 3) * force[c];
    return;
  }
  // Block mass: a node's free components (constrained ones taken as given).
  for (int c : dofs.free_components()) {
    const int i = c / 3, j = c % 3;
    double s = 0.0;
    for (int q = 0; q < 3; ++q) s += mass_inverse[i](j, q) * force[3 * i + q];
    (*acc)[c] = s;
  }
}

void Stepper::Impl::FlowAt(const Vector3d& p, Vector3d* u) const {
  *u = flow ? *flow : Vector3d::Zero();
  if (profile.empty()) return;
  const double depth = surface_height - model->flags.gravity.Height(p);
  double factor = profile.front().second;
  if (depth >= profile.back().first) {
    factor = profile.back().second;
  } else if (depth > profile.front().first) {
    for (std::size_t i = 1; i < profile.size(); ++i) {
      if (depth <= profile[i].first) {
        const auto& [d0, f0] = profile[i - 1];
        const auto& [d1, f1] = profile[i];
        factor = d1 > d0 ? f0 + (f1 - f0) * (depth - d0) / (d1 - d0) : f1;
        break;
      }
    }
  }
  *u *= factor;
}

bool Stepper::Impl::Setup(const model::State& start, const DynamicContext& context,
                          Summary* failure) {
  n = 3 * model->node_count();
  ne = model->element_count();
  StaticContext sc;
  sc.diags = context.diags;
  sc.label = label;
  sc.user_models = context.user_models;
  problem = ForceModel::Create(*model, *sao, sc, start, failure);
  if (!problem) return false;
  user_models = context.user_models != nullptr ? context.user_models : model->user_models.get();
  if (user_models != nullptr) user = physics::UserModelEvaluator::Create(*user_models);

  for (VectorXd* vec : {&x0, &v0, &a0, &xt, &vt, &x, &v, &a, &a_new, &f, &f_prev, &g, &rhs, &delta,
                        &kv, &sums, &elem_force, &rmod}) {
    vec->setZero(n);
  }
  free_before.assign(static_cast<std::size_t>(n), false);
  k = problem->MakeTangentMatrix();
  k.makeCompressed();
  k_valid = false;
  keff = k;
  // Negative pivots accepted (as the Newmark effective matrix may have them); a zero or
  // relatively negligible pivot fails (sparse_solver.h).
  solver = std::make_unique<SparseSolver>(PivotPolicy::kIndefinite);
  solver->Analyze(keff);
  factorized = false;

  elements.assign(static_cast<std::size_t>(ne), {});
  any_damping = false;
  double total_length = 0.0;
  int counted = 0;
  for (int e = 0; e < ne; ++e) {
    const model::Element& el = model->elements[static_cast<std::size_t>(e)];
    ElementInfo& info = elements[static_cast<std::size_t>(e)];
    info.a = el.nodes[0].index();
    info.b = el.nodes[1].index();
    info.straight = el.kind != model::ElementKind::kCatenary;
    info.compression = el.kind == model::ElementKind::kCompression
                           ? physics::Compression::kSupported
                           : physics::Compression::kTensionOnly;
    info.law = &model->material_of(el).law;
    info.ca1 = info.law->damping().ca1;
    info.ea1 = info.law->damping().ea1;
    if (info.straight && info.ca1 > 0.0) any_damping = true;
    if (start.unstretched_lengths[e] > 0.0) {
      total_length += start.unstretched_lengths[e];
      ++counted;
    }
  }
  length_ref = counted > 0 ? total_length / counted : 1.0;
  BuildSlots();
  damp_coef.setZero(ne);
  damp_stiff.setZero(ne);
  damp_tension.setZero(ne);
  damp_dir.assign(static_cast<std::size_t>(ne), Vector3d::Zero());
  visc_start.setZero(ne);
  visc.setZero(ne);
  if (start.viscous_tensions.size() == ne) {
    visc_start = start.viscous_tensions;
    visc = visc_start;
  }
  length_start.setZero(ne);

  relfac.assign(static_cast<std::size_t>(n), 1.0);
  const model::Gravity& grav = model->flags.gravity;
  for (const model::LimitLocation& loc : model->limit_locations) {
    if (!loc.node.valid() || grav.axis < 0) continue;
    const double rf = model->limits[static_cast<std::size_t>(loc.limit_index)].release_factor;
    relfac[static_cast<std::size_t>(3 * loc.node.index() + grav.axis)] = rf;
  }
  // SBUO records.
  sbuo.clear();
  for (std::size_t i = 0; i < sao->sbuo.size(); ++i) {
    const deck::SbuoRecord& rec = sao->sbuo[i];
    const std::string rl = label + ", SBUO record " + Num(static_cast<int>(i) + 1);
    auto err = [&](int word, const char* name, const std::string& what) {
      ReportWord(context.diags, rec.raw, rl, word, name, what);
      failure->messages.push_back(rl + ", word " + Num(word) + " (" + name + "): " + what);
    };
    if (rec.node < 1 || rec.node > model->node_count()) {
      err(2, "NODSUR",
          "node " + Num(rec.node) + " is not defined (PROB declares " + Num(model->node_count()) +
              " nodes)");
      continue;
    }
    int limit = -1;
    for (const model::LimitLocation& loc : model->limit_locations) {
      if (loc.node.number == rec.node) limit = loc.limit_index;
    }
    if (limit < 0 || grav.axis < 0) {
      err(2, "NODSUR", "node " + Num(rec.node) + " has no limit (LLOC) to hold it");
      continue;
    }
    Sbuo s;
    s.component = 3 * (rec.node - 1) + grav.axis;
    s.motion = rec.motion;
    s.amplitude = rec.amplitude;
    s.coordinate = model->limits[static_cast<std::size_t>(limit)].coordinate;
    s.up = -grav.sign;
    if (rec.time_function > 0) {
      s.time_function = model->FindTimeFunction(rec.time_function);
      if (s.time_function < 0) {
        err(4, "IBS", "time function " + Num(rec.time_function) + " is not defined (TFUN)");
        continue;
      }
    }
    sbuo.push_back(s);
  }
  if (!failure->messages.empty()) {
    failure->status = SolveStatus::kFailed;
    return false;
  }
  if (!model->fluids.empty() && grav.axis >= 0) {
    surface_height = -grav.sign * model->fluids.front().surface;
  }
  live_index.assign(static_cast<std::size_t>(model->node_count()), -1);
  for (std::size_t i = 0; i < live.size(); ++i) live_index[live[i].node] = static_cast<int>(i);
  if (override_set) {
    problem->SetFlowOverride([this](const Vector3d& p, double) {
      Vector3d u;
      FlowAt(p, &u);
      return u;
    });
  }
  const double gacc = model->flags.gravity.acceleration;
  accel_floor = 1e-8 * std::max(gacc, 1e-12);
  return true;
}

bool Stepper::Impl::Forces(double t, double h, const VectorXd& xs, const VectorXd& vs,
                           VectorXd* out, bool rayleigh_k) {
  problem->SetKinematics(&vs, t);
  LoadFactors lf;
  if (!problem->TimeFactors(t, &lf, &why)) return false;
  if (!problem->Residual(lf, xs, out, &why)) return false;
  // Material damping (6.13 note 4) on the straight, active, taut (or compressive) elements.
  if (any_damping) {
    for (int e = 0; e < ne; ++e) {
      const ElementInfo& info = elements[static_cast<std::size_t>(e)];
      damp_tension[e] = 0.0;
      damp_coef[e] = 0.0;
      damp_stiff[e] = 0.0;
      if (!info.straight || info.ca1 <= 0.0 || !problem->active(e)) continue;
      const double l0 = problem->unstretched_length(e);
      const Vector3d d = xs.segment<3>(3 * info.b) - xs.segment<3>(3 * info.a);
      const double l = d.norm();
      if (!(l > 0.0) || !(l0 > 0.0)) continue;
      const Vector3d nvec = d / l;
      damp_dir[static_cast<std::size_t>(e)] = nvec;
      double td = 0.0;
      if (info.ea1 > 0.0 && h > 0.0) {
        // Reid-NOAA: Maxwell branch, exact for a constant strain rate over the step.
        const double tau = info.ca1 / info.ea1;
        const double decay = std::exp(-h / tau);
        const double gain = info.ea1 * tau * (1.0 - decay) / h / l0;  // dT_v/dl
        visc[e] = visc_start[e] * decay + gain * (l - length_start[e]);
        td = visc[e];
        damp_stiff[e] = gain;
      } else if (info.ea1 > 0.0) {
        // Reid-NOAA at an instant (h = 0: start accelerations, reactions, a rebuild): the
        // branch carries the tension it has at that state.
        visc[e] = visc_start[e];
        td = visc[e];
      } else {
        // Kelvin: dashpot in parallel, CA1·dε/dt.
        const double ldot = nvec.dot(vs.segment<3>(3 * info.b) - vs.segment<3>(3 * info.a));
        td = info.ca1 * ldot / l0;
        damp_coef[e] = info.ca1 / l0;
      }
      if (info.compression == physics::Compression::kTensionOnly && l <= l0) {
        td = 0.0;  // slack: no tension at all
        damp_coef[e] = 0.0;
        damp_stiff[e] = 0.0;
      } else if (info.compression == physics::Compression::kTensionOnly) {
        // A tension-only element does not push: the damping force takes the law's tension
        // down to zero at most (a fast-contracting taut cable goes slack, not compressive).
        const double t_law = problem->last_tensions()[static_cast<std::size_t>(e)];
        if (t_law + td < 0.0) {
          td = -t_law;
          damp_coef[e] = 0.0;
          damp_stiff[e] = 0.0;
        }
      }
      damp_tension[e] = td;
      out->segment<3>(3 * info.a) += td * nvec;
      out->segment<3>(3 * info.b) -= td * nvec;
    }
  }
  // Rayleigh damping on the free components.
  const DofMap& dofs = problem->dofs();
  if (options.dalpha != 0.0) {
    if (!block_mass) {
      for (int c : dofs.free_components()) (*out)[c] -= options.dalpha * mass.diagonal[c] * vs[c];
    } else {
      for (int c : dofs.free_components()) {
        const int i = c / 3, j = c % 3;
        (*out)[c] -= options.dalpha * mass.blocks[i].row(j).dot(vs.segment<3>(3 * i));
      }
    }
  }
  if (options.dbeta != 0.0 && rayleigh_k && k_valid) {
    SymmetricProduct(k, vs, &kv);
    for (int c : dofs.free_components()) (*out)[c] -= options.dbeta * kv[c];
  }
  if (!out->allFinite()) {
    why = "a nodal force is not finite";
    return false;
  }
  return true;
}

void Stepper::Impl::SetPrescribed(double t1, double h) {
  // SAO MOVE components.
  const std::vector<PrescribedComponent>& pres = problem->prescribed();
  for (int i = 0; i < static_cast<int>(pres.size()); ++i) {
    const PrescribedComponent& p = pres[static_cast<std::size_t>(i)];
    const int c = p.component;
    if (!live.empty() && live_index[c / 3] >= 0) {
      if (!live_active) {  // Step() without live inputs: a live node holds its position
        x[c] = x0[c];
        v[c] = 0.0;
        a[c] = 0.0;
      }
      continue;
    }
    physics::TimeFunctionValue fv;
    if (!problem->PrescribedFunction(i, t1, &fv, &why)) fv = physics::TimeFunctionValue{1, 0, 0};
    switch (p.motion) {
      case deck::MotionCode::kDisplacement:
      case deck::MotionCode::kNone:
        x[c] = origins[c] + p.amplitude * fv.value;
        v[c] = p.amplitude * fv.rate;
        a[c] = p.amplitude * fv.acceleration;
        break;
      case deck::MotionCode::kVelocity:
        v[c] = p.amplitude * fv.value;
        a[c] = p.amplitude * fv.rate;
        x[c] = x0[c] + 0.5 * h * (v0[c] + v[c]);
        break;
      case deck::MotionCode::kAcceleration:
        a[c] = p.amplitude * fv.value;
        v[c] = v0[c] + 0.5 * h * (a0[c] + a[c]);
        x[c] = x0[c] + h * v0[c] + h * h * (a0[c] / 3.0 + a[c] / 6.0);
        break;
    }
  }
  // Live motion: quintic Hermite over the AdvanceTo interval.
  if (live_active) {
    const double span = live_t1 - live_t0;
    const double s = span > 0.0 ? std::clamp((t1 - live_t0) / span, 0.0, 1.0) : 1.0;
    for (const Live& m : live) {
      for (int j = 0; j < 3; ++j) {
        const int c = 3 * m.node + j;
        if (span > 0.0 && s < 1.0 - kWholeStep) {
          Quintic(m.p0[j], m.v0[j], m.a0[j], m.p1[j], m.v1[j], m.a1[j], span, s, &x[c], &v[c],
                  &a[c]);
        } else {
          x[c] = m.p1[j];
          v[c] = m.v1[j];
          a[c] = m.a1[j];
        }
      }
    }
  }
  // SBUO: a held body's vertical component follows its motion.
  for (const Sbuo& s : sbuo) {
    const int c = s.component;
    if (problem->dofs().is_free(c) || problem->is_prescribed(c)) continue;
    physics::TimeFunctionValue fv{1, 0, 0};
    if (s.time_function >= 0) {
      physics::EvaluateTimeFunction(model->time_functions[s.time_function], t1, user.get(), &fv);
    }
    const double amp = s.up * s.amplitude;
    switch (s.motion) {
      case deck::MotionCode::kDisplacement:
      case deck::MotionCode::kNone:
        x[c] = s.coordinate + amp * fv.value;
        v[c] = amp * fv.rate;
        a[c] = amp * fv.acceleration;
        break;
      case deck::MotionCode::kVelocity:
        v[c] = amp * fv.value;
        a[c] = amp * fv.rate;
        x[c] = x0[c] + 0.5 * h * (v0[c] + v[c]);
        break;
      case deck::MotionCode::kAcceleration:
        a[c] = amp * fv.value;
        v[c] = v0[c] + 0.5 * h * (a0[c] + a[c]);
        x[c] = x0[c] + h * v0[c] + h * h * (a0[c] / 3.0 + a[c] / 6.0);
        break;
    }
  }
}

double Stepper::Impl::DNorm(const VectorXd& corr) const {
  const DofMap& dofs = problem->dofs();
  double num = 0.0, den = 0.0;
  for (int c : dofs.free_components()) {
    num += corr[c] * corr[c];
    const double dq = x[c] - x0[c];
    den += dq * dq;
  }
  const int nf = std::max(dofs.free_count(), 1);
  // In DYN the norm selection is the opposite of the static one (SOLU note 2): DERR > 0 is
  // relative to the step's displacement increment, DERR < 0 the RMS (L).
  if (options.derr > 0.0) {
    const double floor = nf * (1e-10 * length_ref) * (1e-10 * length_ref);
    return std::sqrt(num / std::max(den, floor));
  }
  return std::sqrt(num / nf);
}

bool Stepper::Impl::EstimateAt(const model::State& state, double* est) {
  // Forces at the state (for the drag damping), then the tangent and Gershgorin bounds.
  x = state.positions;
  v = state.velocities;
  if (!Forces(state.time, 0.0, x, v, &f, false)) return false;
  if (!problem->Tangent(1.0, x, TangentOptions{}, &k, &why)) return false;
  k_valid = true;
  FreeAbsRowSums(k, problem->dofs(), &sums);
  const VectorXd& cd = problem->drag_damping();
  // Material damping per component: Σ over elements at the node of 2·CA1/l0 (Gershgorin).
  rhs.setZero();
  for (int e = 0; e < ne; ++e) {
    const ElementInfo& info = elements[static_cast<std::size_t>(e)];
    if (!info.straight || info.ca1 <= 0.0 || !problem->active(e)) continue;
    const double l0 = problem->unstretched_length(e);
    if (!(l0 > 0.0)) continue;
    const double c = info.ea1 > 0.0 ? 0.0 : 2.0 * info.ca1 / l0;
    const double s = info.ea1 > 0.0 ? 2.0 * info.ea1 / l0 : 0.0;
    for (int j = 0; j < 3; ++j) {
      rhs[3 * info.a + j] += c;
      rhs[3 * info.b + j] += c;
      sums[3 * info.a + j] += s;
      sums[3 * info.b + j] += s;
    }
  }
  double omega2 = 0.0, zeta = 0.0;
  for (int c : problem->dofs().free_components()) {
    const double m = mass.diagonal[c];
    if (!(m > 0.0)) continue;
    omega2 = std::max(omega2, sums[c] / m);
    zeta = std::max(zeta, (cd[c] + rhs[c] + options.dbeta * sums[c]) / m + options.dalpha);
  }
  const double beta = options.beta, gamma = options.gamma;
  double h = std::numeric_limits<double>::infinity();
  if (omega2 > 0.0 || zeta > 0.0) {
    // β ω² h² + γ ζ h = ρ.
    const double qa = beta * omega2, qb = gamma * zeta;
    const double hc = qa > 0.0 ? (-qb + std::sqrt(qb * qb + 4.0 * qa * kContraction)) / (2.0 * qa)
                               : kContraction / qb;
    h = hc;
    if (gamma / 2.0 > beta && omega2 > 0.0) {
      h = std::min(h, kStabilityFraction / std::sqrt((gamma / 2.0 - beta) * omega2));
    }
  }
  if (!std::isfinite(h)) h = options.tmax > options.t0 ? (options.tmax - options.t0) / 100.0 : 1.0;
  if (options.method == DynamicMethod::kNewmarkIterated) h *= kImplicitEstimateFactor;
  *est = h;
  return true;
}

bool Stepper::Impl::StartAccelerations(model::State* state) {
  x = state->positions;
  v = state->velocities;
  a.setZero();
  x0 = x;
  v0 = v;
  a0 = a;
  for (int e = 0; e < ne; ++e) {
    const ElementInfo& info = elements[static_cast<std::size_t>(e)];
    length_start[e] = (x.segment<3>(3 * info.b) - x.segment<3>(3 * info.a)).norm();
  }
  SetPrescribed(state->time, 0.0);
  if (options.dbeta != 0.0) {
    if (!problem->Tangent(1.0, x, TangentOptions{}, &k, &why)) return false;
    k_valid = true;
  }
  if (!Forces(state->time, 0.0, x, v, &f, true)) return false;
  ApplyMinv(f, &a);
  f_prev = f;
  state->positions = x;
  state->velocities = v;
  state->accelerations = a;
  return true;
}

bool Stepper::Impl::AssembleEffective(double h) {
  const double beta = options.beta, gamma = options.gamma, alpha = options.alpha;
  const double w = 1.0 + alpha;
  const double cfac = gamma / (beta * h);
  const double kscale = w * (1.0 + cfac * options.dbeta);
  const double mscale = 1.0 / (beta * h * h) + w * cfac * options.dalpha;
  const int nnz = static_cast<int>(k.nonZeros());
  const double* kv_ = k.valuePtr();
  double* ev = keff.valuePtr();
  for (int q = 0; q < nnz; ++q) ev[q] = kscale * kv_[q];
  const DofMap& dofs = problem->dofs();
  // Constrained components: identity rows (k has 1 on their diagonal).
  for (int c = 0; c < n; ++c) {
    if (!dofs.is_free(c)) ev[diag_slot[c]] = 1.0;
  }
  const int nn = model->node_count();
  for (int i = 0; i < nn; ++i) {
    const Matrix3d& mb = mass.blocks[static_cast<std::size_t>(i)];
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c, ++q) {
        const int cr = 3 * i + r, cc = 3 * i + c;
        if (!dofs.is_free(cr) || !dofs.is_free(cc)) continue;
        ev[node_slots[i][q]] += mscale * mb(r, c);
      }
    }
  }
  // The drag's (and the bodies', the seabed's) damping matrix, its element blocks whole.
  problem->AddDampingMatrix(w * cfac, &keff);
  if (any_damping) {
    for (int e = 0; e < ne; ++e) {
      const ElementInfo& info = elements[static_cast<std::size_t>(e)];
      const double coef = w * (cfac * damp_coef[e] + damp_stiff[e]);
      if (coef == 0.0 || info.a == info.b) continue;
      const Vector3d& nd = damp_dir[static_cast<std::size_t>(e)];
      const Matrix3d blk = coef * nd * nd.transpose();
      int q = 0;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c <= r; ++c, ++q) {
          if (dofs.is_free(3 * info.a + r) && dofs.is_free(3 * info.a + c)) {
            ev[info.da[q]] += blk(r, c);
          }
          if (dofs.is_free(3 * info.b + r) && dofs.is_free(3 * info.b + c)) {
            ev[info.db[q]] += blk(r, c);
          }
        }
      }
      const int hi = std::max(info.a, info.b), lo = std::min(info.a, info.b);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          if (dofs.is_free(3 * hi + r) && dofs.is_free(3 * lo + c) && info.off[3 * r + c] >= 0) {
            ev[info.off[3 * r + c]] -= blk(r, c);
          }
        }
      }
    }
  }
  const FactorResult factor = solver->Factorize(keff);
  if (!factor.ok()) {
    why = DecompositionFailedMessage(std::max(factor.component, 0));
    factorized = false;
    return false;
  }
  factorized = true;
  factor_h = h;
  return true;
}

Stepper::Impl::Outcome Stepper::Impl::TryDim(double h, double t1, StepReport* report, double* n1,
                                             double* n2, int* kount) {
  const double beta = options.beta, gamma = options.gamma;
  const DofMap& dofs = problem->dofs();
  const double bh2 = beta * h * h, gh = gamma * h;
  for (int c : dofs.free_components()) {
    xt[c] = x0[c] + h * v0[c] + h * h * (0.5 - beta) * a0[c];
    vt[c] = v0[c] + h * (1.0 - gamma) * a0[c];
    a[c] = a0[c];
  }
  double prev = std::numeric_limits<double>::infinity();
  int increases = 0;
  *n1 = 0.0;
  *n2 = 0.0;
  for (int it = 1;; ++it) {
    *kount = it;
    for (int c : dofs.free_components()) {
      x[c] = xt[c] + bh2 * a[c];
      v[c] = vt[c] + gh * a[c];
    }
    if (!Forces(t1, h, x, v, &f, true)) return Outcome::kDiverged;
    ApplyMinv(f, &a_new);
    ++report->iterations;
    // The component with the largest acceleration (signal a).
    int cmax = -1;
    double amax = 0.0;
    double dmax = 0.0;
    for (int c : dofs.free_components()) {
      if (std::abs(a[c]) > amax) {
        amax = std::abs(a[c]);
        cmax = c;
      }
      delta[c] = bh2 * (a_new[c] - a[c]);
      dmax = std::max(dmax, std::abs(delta[c]));
    }
    for (int c : dofs.free_components()) a[c] = a_new[c];
    for (int c : dofs.free_components()) x[c] = xt[c] + bh2 * a[c];
    const double dn = DNorm(delta);
    *n1 = *n2;
    *n2 = dn;
    if (!std::isfinite(dn)) return Outcome::kDiverged;
    if (dn <= std::abs(options.derr)) {
      for (int c : dofs.free_components()) v[c] = vt[c] + gh * a[c];
      report->residual = dn;
      return Outcome::kConverged;
    }
    // (a), read as a divergence signal only while DNORM is not decreasing: in a contracting
    // iteration the largest acceleration may still double after a poor predictor.
    if (it >= 2 && cmax >= 0 && amax > accel_floor && std::abs(a_new[cmax]) > 2.0 * amax &&
        dn >= prev) {
      return Outcome::kDiverged;
    }
    if (dn > kDivergeNorm || dmax > kDivergeIncrement) return Outcome::kDiverged;  // (b), (d)
    increases = dn > prev ? increases + 1 : 0;
    if (increases >= kIncreases) return Outcome::kDiverged;  // (c)
    prev = dn;
    if (it >= options.lmiter) return Outcome::kDiverged;  // (e)
  }
}

Stepper::Impl::Outcome Stepper::Impl::TryNewmark(double h, double t1, StepReport* report,
                                                 double* n1, double* n2, int* kount) {
  const double beta = options.beta, gamma = options.gamma, alpha = options.alpha;
  const DofMap& dofs = problem->dofs();
  const bool rfb = options.method == DynamicMethod::kNewmarkRfb;
  const double bh2 = beta * h * h, gh = gamma * h;
  for (int c : dofs.free_components()) {
    xt[c] = x0[c] + h * v0[c] + h * h * (0.5 - beta) * a0[c];
    vt[c] = v0[c] + h * (1.0 - gamma) * a0[c];
    a[c] = a0[c];
    x[c] = xt[c] + bh2 * a[c];
    v[c] = vt[c] + gh * a[c];
  }
  // Tangent at the predictor (also the Rayleigh K of the step).
  bool refactor = !rfb || !factorized || factor_h != h || t1 >= next_update;
  if (refactor || options.dbeta != 0.0) {
    if (!problem->Tangent(1.0, x, TangentOptions{}, &k, &why)) return Outcome::kFailed;
    k_valid = true;
  }
  if (!Forces(t1, h, x, v, &f, true)) return Outcome::kDiverged;
  if (refactor) {
    if (!AssembleEffective(h)) return Outcome::kFailed;
    if (rfb) {
      double dtu = options.dtu > 0.0 ? options.dtu : h;
      if (options.dtu <= 0.0 && options.dtu_scale > 0.0) dtu = options.dtu_scale * dt_limit;
      next_update = t1 + dtu - kWholeStep * h;
    }
  }
  double prev = std::numeric_limits<double>::infinity();
  int increases = 0;
  *n1 = 0.0;
  *n2 = 0.0;
  const double w = 1.0 + alpha;
  for (int it = 1;; ++it) {
    *kount = it;
    rhs.setZero();
    if (!block_mass) {
      for (int c : dofs.free_components()) {
        rhs[c] = w * f[c] - alpha * f_prev[c] - mass.diagonal[c] * a[c];
      }
    } else {
      for (int c : dofs.free_components()) {
        const int i = c / 3, j = c % 3;
        rhs[c] = w * f[c] - alpha * f_prev[c] - mass.blocks[i].row(j).dot(a.segment<3>(3 * i));
      }
    }
    if (it > 1 && !rfb) {
      const double rn =
          ResidualNorm(dofs, rhs, options.rerr, problem->LastMaxTension(), problem->load_scale());
      if (*n2 <= std::abs(options.derr) && rn <= std::abs(options.rerr)) {
        report->residual = *n2;
        return Outcome::kConverged;
      }
      if (it > options.lmiter) return Outcome::kDiverged;  // (e)
    }
    if (!solver->Solve(rhs, &delta)) return Outcome::kDiverged;
    ++report->iterations;
    double dmax = 0.0;
    for (int c : dofs.free_components()) {
      x[c] += delta[c];
      a[c] += delta[c] / bh2;
      v[c] += gh * delta[c] / bh2;
      dmax = std::max(dmax, std::abs(delta[c]));
    }
    double dn = DNorm(delta);
    if (!rfb && it >= 2 && std::isfinite(dn) && dn > kSlowNewton * prev) {
      // A Newton iteration that hardly contracts (a tension-only element switching between
      // slack and taut, a dashpot switching off: a 2-cycle): take half the correction.
      for (int c : dofs.free_components()) {
        x[c] -= 0.5 * delta[c];
        a[c] -= 0.5 * delta[c] / bh2;
        v[c] -= 0.5 * gh * delta[c] / bh2;
      }
      dn *= 0.5;
    }
    *n1 = *n2;
    *n2 = dn;
    if (!std::isfinite(dn) || dn > kDivergeNorm || dmax > kDivergeIncrement) {
      return Outcome::kDiverged;  // (b), (d)
    }
    if (rfb) {
      report->residual = dn;
      // The forces at the new state: the next step's f_prev (HHT) and the tensions.
      if (!Forces(t1, h, x, v, &f, true)) return Outcome::kDiverged;
      return Outcome::kConverged;
    }
    increases = dn > prev ? increases + 1 : 0;
    if (increases >= kIncreases) return Outcome::kDiverged;  // (c)
    prev = dn;
    if (!Forces(t1, h, x, v, &f, true)) return Outcome::kDiverged;
  }
}

Stepper::Impl::Outcome Stepper::Impl::TryStep(double h, double t0, int /*step_number*/,
                                              StepReport* report, double* n1, double* n2,
                                              int* kount) {
  const double t1 = t0 + h;
  x = x0;
  v = v0;
  a = a0;
  visc = visc_start;
  if (!PreviewPayout(t0, t1)) return Outcome::kFailed;
  SetPrescribed(t1, h);
  if (options.method == DynamicMethod::kDim) {
    if (options.dbeta != 0.0) {
      if (!problem->Tangent(1.0, x0, TangentOptions{}, &k, &why)) return Outcome::kFailed;
      k_valid = true;
    }
    return TryDim(h, t1, report, n1, n2, kount);
  }
  return TryNewmark(h, t1, report, n1, n2, kount);
}

void Stepper::Impl::Accept(double t1, model::State* state) {
  const DofMap& dofs = problem->dofs();
  // Limits: impose where a free node crossed (contact: its velocity and acceleration
  // components zeroed), release where the net pull off the limit exceeds RELFAC times the
  // external loads (6.10 note 3).
  for (int c = 0; c < n; ++c) free_before[c] = dofs.is_free(c);
  const LimitChange imposed = problem->ImposeLimits(&x);
  if (imposed.any()) {
    for (int c = 0; c < n; ++c) {
      if (free_before[c] && !problem->dofs().is_free(c)) {
        v[c] = 0.0;
        a[c] = 0.0;
      }
    }
  }
  if (problem->imposed_limit_count() > 0) {
    // Element forces E at the nodes (tension and damping), the external X = R − E.
    elem_force.setZero();
    const std::vector<double>& tens = problem->last_tensions();
    for (int e = 0; e < ne; ++e) {
      const ElementInfo& info = elements[static_cast<std::size_t>(e)];
      if (!info.straight || !problem->active(e)) continue;
      const Vector3d d = x.segment<3>(3 * info.b) - x.segment<3>(3 * info.a);
      const double l = d.norm();
      if (!(l > 0.0)) continue;
      const double t = tens[static_cast<std::size_t>(e)] + (any_damping ? damp_tension[e] : 0.0);
      elem_force.segment<3>(3 * info.a) += t * d / l;
      elem_force.segment<3>(3 * info.b) -= t * d / l;
    }
    for (int c = 0; c < n; ++c) rmod[c] = f[c] + (relfac[c] - 1.0) * (f[c] - elem_force[c]);
    problem->ReleaseLimits(rmod);
  }
  state->time = t1;
  state->positions = x;
  state->velocities = v;
  state->accelerations = a;
  const std::vector<double>& tens = problem->last_tensions();
  if (state->tensions.size() != ne) state->tensions.resize(ne);
  for (int e = 0; e < ne; ++e) {
    state->tensions[e] = tens[static_cast<std::size_t>(e)] + (any_damping ? damp_tension[e] : 0.0);
    state->unstretched_lengths[e] = problem->unstretched_length(e);
    state->active[static_cast<std::size_t>(e)] = problem->active(e);
  }
  const std::vector<model::Constraint>& fix = problem->fixity();
  for (int c = 0; c < n; ++c) state->fixity[static_cast<std::size_t>(c)] = fix[c];
  if (any_damping) state->viscous_tensions = visc;
  f_prev = f;
}

StepReport Stepper::Impl::StepImpl(model::State* state, double max_dt) {
  StepReport report;
  report.time = state->time;
  double h = dt;
  if (max_dt > 0.0 && max_dt < dt * (1.0 - kWholeStep)) h = max_dt;
  const double t0 = state->time;
  x0 = state->positions;
  v0 = state->velocities;
  if (state->accelerations.size() == n) {
    a0 = state->accelerations;
  } else {
    a0.setZero();
  }
  if (state->viscous_tensions.size() == ne) {
    visc_start = state->viscous_tensions;
  } else {
    visc_start.setZero();
  }
  for (int e = 0; e < ne; ++e) {
    const ElementInfo& info = elements[static_cast<std::size_t>(e)];
    length_start[e] = (x0.segment<3>(3 * info.b) - x0.segment<3>(3 * info.a)).norm();
  }
  problem->SaveLimits();
  step_state = state;
  if (payout && payout->end_count() > 0) {
    for (std::size_t i = 0; i < live_rates.size() && static_cast<int>(i) < payout->end_count();
         ++i) {
      payout->SetRate(static_cast<int>(i), live_rates[i]);
    }
    for (int i = 0; i < payout->end_count(); ++i) {
      const int e = payout->status(i).payout_element.index();
      payout_start_l0[static_cast<std::size_t>(i)] = state->unstretched_lengths[e];
    }
  }
  int reductions = 0;
  for (;;) {
    double n1 = 0.0, n2 = 0.0;
    int kount = 0;
    const Outcome out = TryStep(h, t0, steps + 1, &report, &n1, &n2, &kount);
    if (out == Outcome::kConverged) break;
    problem->RestoreLimits();
    UndoPreview();
    if (out == Outcome::kFailed) {
      report.status = SolveStatus::kFailed;
      report.messages.push_back(why);
      report.messages.push_back("DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME " + Real(t0 + h) +
                                " WITH A TIME INCREMENT OF " + Real(h) + " LAST TWO NORMS " +
                                Real(n1) + " " + Real(n2));
      factorized = false;
      return report;
    }
    report.messages.push_back("DIVERGING NONLINEAR ITERATION AT TIME " + Real(t0 + h) + " STEP " +
                              Num(steps + 1) + " WITH A TIME INCREMENT OF " + Real(h) +
                              " LAST TWO NORMS " + Real(n1) + " " + Real(n2) +
                              " KOUNT = " + Num(kount));
    if (options.jmpdt < 0 || reductions >= options.konvrt) {
      report.status = SolveStatus::kFailed;
      report.messages.push_back("DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME " + Real(t0 + h) +
                                " WITH A TIME INCREMENT OF " + Real(h) + " LAST TWO NORMS " +
                                Real(n1) + " " + Real(n2));
      factorized = false;
      return report;
    }
    // A new upper bound from the state at the step's start, and a halved step.
    model::State& s = *state;
    double est = 0.0;
    const bool have_est = EstimateAt(s, &est);
    double reduced = 0.5 * h;
    if (have_est && est > 0.0) reduced = std::min(reduced, est * options.dt_scale);
    ++reductions;
    ++report.reductions;
    dt = reduced;
    dt_limit = std::min(dt_limit, std::max(reduced, have_est ? est * options.dt_scale : reduced));
    good_steps = 0;
    h = std::min(dt, h);
    report.messages.push_back("TIME STEP REDUCED TO " + Real(h) + " ON STEP " + Num(steps + 1) +
                              " NORM = " + Real(n2));
    factorized = false;
  }
  Accept(t0 + h, state);
  if (payout && payout->end_count() > 0 && !AdvancePayout(t0, t0 + h, state, &report)) {
    report.status = SolveStatus::kFailed;
    return report;
  }
  ++steps;
  ++report.substeps;
  report.dt = h;
  report.time = state->time;
  // Growth after JMPDT converged steps at a reduced step (never above the limit).
  if (h == dt) ++good_steps;
  if (options.jmpdt > 0 && dt < dt_limit && good_steps >= options.jmpdt) {
    dt = std::min(2.0 * dt, dt_limit);
    good_steps = 0;
    report.messages.push_back("NEW STEP SIZE = " + Real(dt));
  }
  state->step_control.time_step = dt;
  state->step_control.time_step_limit = dt_limit;
  state->step_control.reductions = 0;
  state->step_control.good_steps = good_steps;
  state->step_control.steps = steps;
  return report;
}

// ---------------------------------------------------------------------------------------------

bool Stepper::Impl::Rebuild(const model::State& state, const DynamicContext& context,
                            Summary* failure) {
  if (!Setup(state, context, failure)) return false;
  if (!ComputeMass(state, &why)) {
    failure->status = SolveStatus::kFailed;
    failure->messages.push_back(label + ": " + why);
    return false;
  }
  // The forces at the state: HHT's F_n (and the tensions).
  x = state.positions;
  v = state.velocities;
  if (state.accelerations.size() == n) a = state.accelerations;
  if (options.dbeta != 0.0) {
    if (!problem->Tangent(1.0, x, TangentOptions{}, &k, &why)) return false;
    k_valid = true;
  }
  if (!Forces(state.time, 0.0, x, v, &f, true)) {
    failure->status = SolveStatus::kFailed;
    failure->messages.push_back(label + ": " + why);
    return false;
  }
  f_prev = f;
  return true;
}

bool Stepper::Impl::AdvancePayout(double t0, double t1, model::State* state, StepReport* report) {
  // The payout ends advance after the accepted step, which was solved with the lengths at its
  // end (PreviewPayout): Advance starts from the lengths at the step's start and gives the
  // same lengths (and performs the events due at t1 on the converged state).
  for (int i = 0; i < payout->end_count(); ++i) {
    const int e = payout->status(i).payout_element.index();
    state->unstretched_lengths[e] = payout_start_l0[static_cast<std::size_t>(i)];
  }
  if (!payout->Advance(t0, t1, model.get(), state, &payout_report, &why)) {
    report->messages.push_back(label + ": " + why);
    return false;
  }
  if (!payout_report.topology_changed()) {
    for (int i = 0; i < payout->end_count(); ++i) {
      const int e = payout->status(i).payout_element.index();
      problem->SetUnstretchedLength(e, state->unstretched_lengths[e]);
    }
    if (Update(*model, *state, options.mass, &mass)) {
      const int nn = model->node_count();
      for (int i = 0; i < nn; ++i) {
        const Matrix3d& b = mass.blocks[static_cast<std::size_t>(i)];
        if (block_mass) {
          mass_inverse[i] =
              std::abs(b.determinant()) > 0.0 ? Matrix3d(b.inverse()) : Matrix3d::Zero();
        } else {
          for (int j = 0; j < 3; ++j) mass_inverse[i](j, j) = b(j, j) > 0.0 ? 1.0 / b(j, j) : 0.0;
        }
      }
    }
    for (const PayoutEvent& ev : payout_report.events) report->messages.push_back(ev.message);
    return true;
  }
  // A topology event: the new sizes, the MOVE handed to the new payout node, a new problem.
  const int n_new = 3 * model->node_count();
  const int ne_new = model->element_count();
  auto grow = [](VectorXd* vec, int size, const VectorXd* fill) {
    const int old = static_cast<int>(vec->size());
    if (old == size) return;
    vec->conservativeResize(size);
    for (int i = old; i < size; ++i) (*vec)[i] = fill != nullptr ? (*fill)[i] : 0.0;
  };
  grow(&state->accelerations, n_new, nullptr);
  grow(&origins, n_new, &state->positions);
  if (state->viscous_tensions.size() > 0) grow(&state->viscous_tensions, ne_new, nullptr);
  for (const PayoutEvent& ev : payout_report.events) {
    report->messages.push_back(ev.message);
    if (ev.old_payout_node == ev.new_payout_node) continue;
    for (deck::MoveRecord& rec : sao->move) {
      if (rec.node == ev.old_payout_node.number) rec.node = ev.new_payout_node.number;
    }
    const int o = 3 * ev.old_payout_node.index(), nw = 3 * ev.new_payout_node.index();
    for (int j = 0; j < 3; ++j) origins[nw + j] = origins[o + j];
    for (Live& l : live) {
      if (l.node == ev.old_payout_node.index()) l.node = ev.new_payout_node.index();
    }
  }
  state->move_origins = origins;
  DynamicContext ctx;
  ctx.label = label;
  ctx.user_models = user_models;
  Summary failure;
  if (!Rebuild(*state, ctx, &failure)) {
    for (std::string& m : failure.messages) report->messages.push_back(std::move(m));
    return false;
  }
  // The accelerations from the equations of motion at the new configuration.
  ApplyMinv(f, &a);
  for (int c = 0; c < n; ++c) {
    if (!problem->dofs().is_free(c)) a[c] = state->accelerations[c];
  }
  state->accelerations = a;
  report->topology_changed = true;
  report->rebuilt = true;
  return true;
}

bool Stepper::Impl::PreviewPayout(double t0, double t1) {
  if (!payout || payout->end_count() == 0 || step_state == nullptr) return true;
  for (int i = 0; i < payout->end_count(); ++i) {
    const int e = payout->status(i).payout_element.index();
    double l0 = 0.0;
    if (!payout->PreviewLength(i, t0, t1, *step_state, &l0, &why)) return false;
    problem->SetUnstretchedLength(e, l0);
  }
  return true;
}

void Stepper::Impl::UndoPreview() {
  if (!payout || payout->end_count() == 0 || step_state == nullptr) return;
  for (int i = 0; i < payout->end_count(); ++i) {
    problem->SetUnstretchedLength(payout->status(i).payout_element.index(),
                                  payout_start_l0[static_cast<std::size_t>(i)]);
  }
}

Stepper::Stepper(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Stepper::Stepper(Stepper&&) noexcept = default;
Stepper& Stepper::operator=(Stepper&&) noexcept = default;
Stepper::~Stepper() = default;

std::optional<Stepper> Stepper::Create(const model::Model& model, const deck::Sao* sao,
                                       const DynamicOptions& options, const DynamicContext& context,
                                       model::State* start, Summary* failure) {
  Summary local;
  if (failure == nullptr) failure = &local;
  *failure = Summary{};
  auto impl = std::make_unique<Impl>();
  Impl& s = *impl;
  s.model = std::make_unique<model::Model>(model);
  s.sao = std::make_unique<deck::Sao>(sao != nullptr ? *sao : deck::Sao{});
  s.sao->type = deck::SaoType::kDyn;
  s.sao_moves = s.sao->move.size();
  s.options = options;
  s.label = context.label.empty() ? std::string("DYN subanalysis") : context.label;
  auto fail = [&](const std::string& m) -> std::optional<Stepper> {
    failure->status = SolveStatus::kFailed;
    if (!m.empty()) failure->messages.push_back(m);
    return std::nullopt;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(s.label + ": " + why);
  const int nn = model.node_count();
  const int ne = model.element_count();
  if (start->positions.size() != 3 * nn || start->velocities.size() != 3 * nn ||
      start->unstretched_lengths.size() != ne ||
      start->fixity.size() != static_cast<std::size_t>(3 * nn)) {
    return fail(s.label + ": the start state does not match the model");
  }
  if (!model.flags.dynamics) {
    return fail(s.label + ": PROB JDYN = -1 (no mass and acceleration terms): DYN not allowed");
  }
  const bool fresh = !context.continuation;
  if (fresh) start->time = options.t0;

  // IMPA (fresh runs): IOPT 1 adds the body to the model; IOPT 0 only its mass.
  std::vector<std::pair<int, Vector3d>> impacts;
  if (fresh) {
    for (std::size_t i = 0; i < s.sao->impa.size(); ++i) {
      const deck::ImpaRecord& rec = s.sao->impa[i];
      const std::string rl = s.label + ", IMPA record " + Num(static_cast<int>(i) + 1);
      if (rec.node < 1 || rec.node > nn) {
        const std::string what =
            "node " + Num(rec.node) + " is not defined (PROB declares " + Num(nn) + " nodes)";
        ReportWord(context.diags, rec.raw, rl, 2, "IMPNOB", what);
        failure->messages.push_back(rl + ", word 2 (IMPNOB): " + what);
        continue;
      }
      const int body = model.FindBody(rec.body);
      if (body < 0) {
        const std::string what = "body " + Num(rec.body) + " is not defined (BODY)";
        ReportWord(context.diags, rec.raw, rl, 3, "IMPBOB", what);
        failure->messages.push_back(rl + ", word 3 (IMPBOB): " + what);
        continue;
      }
      model::BodyLocation loc;
      loc.body_index = body;
      loc.node = model::NodeId{rec.node};
      loc.record_index = -1;
      impacts.emplace_back(rec.node - 1,
                           Vector3d(rec.velocity[0], rec.velocity[1], rec.velocity[2]));
      if (rec.weight == deck::ImpactWeight::kNewBody) {
        s.model->body_locations.push_back(loc);
      } else {
        s.mass_only_bodies.push_back(loc);
      }
    }
    // INIT (7.1.5), in deck order.
    for (std::size_t i = 0; i < s.sao->init.size(); ++i) {
      const deck::InitRecord& rec = s.sao->init[i];
      const Vector3d vi(rec.velocity[0], rec.velocity[1], rec.velocity[2]);
      if (rec.all_nodes) {
        for (int nd = 0; nd < nn; ++nd) start->velocities.segment<3>(3 * nd) = vi;
        continue;
      }
      const std::string rl = s.label + ", INIT record " + Num(static_cast<int>(i) + 1);
      const int last = rec.last > 0 ? rec.last : rec.first;
      const int inc = rec.increment > 0 ? rec.increment : 1;
      bool bad = false;
      for (int nd : {rec.first, last}) {
        if (nd < 1 || nd > nn) {
          const int word = nd == rec.first ? 5 : 6;
          const char* name = word == 5 ? "NBEG" : "NEND";
          const std::string what =
              "node " + Num(nd) + " is not defined (PROB declares " + Num(nn) + " nodes)";
          ReportWord(context.diags, rec.raw, rl, word, name, what);
          failure->messages.push_back(rl + ", word " + Num(word) + " (" + name + "): " + what);
          bad = true;
          break;
        }
      }
      if (bad) continue;
      for (int nd = rec.first; nd <= last; nd += inc)
        start->velocities.segment<3>(3 * (nd - 1)) = vi;
    }
    if (!failure->messages.empty()) return fail("");
  }

  if (!s.Setup(*start, context, failure)) return fail("");
  {
    StaticContext pc;
    pc.diags = context.diags;
    pc.label = s.label;
    pc.user_models = context.user_models;
    s.payout = Payout::Create(*s.model, *s.sao, pc, *start, options.payout, failure);
    if (!s.payout) return fail("");
    s.payout_start_l0.assign(static_cast<std::size_t>(s.payout->end_count()), 0.0);
  }
  // Fixed components carry no velocity (INIT applies to the free ones).
  if (fresh) {
    start->positions = s.problem->start_positions();
    for (int c = 0; c < 3 * nn; ++c) {
      if (!s.problem->dofs().is_free(c) && !s.problem->is_prescribed(c)) {
        start->velocities[c] = 0.0;
      }
    }
  }
  // MOVE code 1 origins: the run's start positions (kept by a continuation).
  if (fresh || start->move_origins.size() != 3 * nn) start->move_origins = start->positions;
  s.origins = start->move_origins;
  // The mass: impacts conserve momentum.
  if (!impacts.empty()) {
    std::vector<model::BodyLocation> keep = s.mass_only_bodies;
    model::Model before = model;
    NodalMass m0 = ComputeNodalMass(before, *start, options.mass);
    if (!s.ComputeMass(*start, &why)) return fail(s.label + ": " + why);
    for (const auto& [node, vib] : impacts) {
      for (int j = 0; j < 3; ++j) {
        const int c = 3 * node + j;
        if (!s.problem->dofs().is_free(c)) continue;
        const double mb = s.mass.diagonal[c], ma = m0.diagonal[c];
        if (mb > 0.0) start->velocities[c] = (ma * start->velocities[c] + (mb - ma) * vib[j]) / mb;
      }
    }
  } else if (!s.ComputeMass(*start, &why)) {
    return fail(s.label + ": " + why);
  }
  for (int c : s.problem->dofs().free_components()) {
    if (!(s.mass.diagonal[c] > 0.0)) {
      return fail("IMPROPERLY DEFINED DYNAMIC PROBLEM COMPONENT " + Num(c + 1) + " HAS NO MASS");
    }
  }

  // Start accelerations (or the continuation's), and F_n.
  const bool keep_acc = !fresh && start->accelerations.size() == 3 * nn;
  if (keep_acc) {
    if (!s.Rebuild(*start, context, failure)) return fail("");
  } else if (!s.StartAccelerations(start)) {
    return fail(s.label + ": " + s.why);
  }

  // The time step.
  const model::State::StepControl& sc = start->step_control;
  if (!fresh && sc.time_step > 0.0) {
    s.dt = sc.time_step;
    s.dt_limit = sc.time_step_limit > 0.0 ? sc.time_step_limit : sc.time_step;
    s.good_steps = sc.good_steps;
    s.steps = sc.steps;
  } else {
    if (options.dt > 0.0) {
      s.dt = options.dt;
    } else {
      double est = 0.0;
      if (!s.EstimateAt(*start, &est)) return fail(s.label + ": " + s.why);
      s.dt = est * options.dt_scale;
    }
    s.dt_limit = s.dt;
    s.good_steps = 0;
    s.steps = 0;
    start->step_control = model::State::StepControl{};
    start->step_control.last_output = start->time;
    start->step_control.last_save = start->time;
  }
  if (!(s.dt > 0.0) || !std::isfinite(s.dt)) {
    return fail(s.label + ": the time step could not be determined (DT = " + Real(s.dt) + ")");
  }
  start->step_control.time_step = s.dt;
  start->step_control.time_step_limit = s.dt_limit;
  start->step_control.good_steps = s.good_steps;
  start->step_control.steps = s.steps;
  if (start->tensions.size() != ne) start->tensions.setZero(ne);
  const std::vector<double>& tens = s.problem->last_tensions();
  for (int e = 0; e < ne; ++e) start->tensions[e] = tens[static_cast<std::size_t>(e)];
  failure->status = SolveStatus::kCompleted;
  return Stepper(std::move(impl));
}

StepReport Stepper::Step(model::State* state, double max_dt) {
  impl_->live_active = false;
  impl_->live_rates.clear();
  return impl_->StepImpl(state, max_dt);
}

StepReport Stepper::AdvanceTo(double t_end, const StepInputs& inputs, model::State* state) {
  Impl& s = *impl_;
  StepReport total;
  total.time = state->time;
  // The moved-node set: a change rebuilds the problem with MOVE records for the live nodes.
  bool same = inputs.moved.size() == s.live.size();
  for (std::size_t i = 0; same && i < inputs.moved.size(); ++i) {
    same = inputs.moved[i].node - 1 == s.live[i].node;
  }
  if (!same) {
    s.sao->move.resize(s.sao_moves);
    s.live.clear();
    for (const StepInputs::Motion& m : inputs.moved) {
      if (m.node < 1 || m.node > s.model->node_count()) {
        total.status = SolveStatus::kFailed;
        total.messages.push_back(s.label + ": moved node " + Num(m.node) + " is not defined");
        return total;
      }
      deck::MoveRecord rec;
      rec.node = m.node;
      for (deck::MoveComponent& c : rec.components) {
        c.motion = deck::MotionCode::kDisplacement;
        c.variation = 0;
        c.amplitude = 0.0;
      }
      s.sao->move.push_back(rec);
      Impl::Live l;
      l.node = m.node - 1;
      s.live.push_back(l);
    }
    DynamicContext ctx;
    ctx.label = s.label;
    ctx.user_models = s.user_models;
    Summary failure;
    if (!s.Rebuild(*state, ctx, &failure)) {
      total.status = SolveStatus::kFailed;
      total.messages = failure.messages;
      return total;
    }
    total.rebuilt = true;
  }
  for (std::size_t i = 0; i < inputs.moved.size(); ++i) {
    Impl::Live& l = s.live[i];
    const int c = 3 * l.node;
    l.p0 = state->positions.segment<3>(c);
    l.v0 = state->velocities.segment<3>(c);
    l.a0 = state->accelerations.size() == s.n ? Vector3d(state->accelerations.segment<3>(c))
                                              : Vector3d::Zero();
    l.p1 = inputs.moved[i].position;
    l.v1 = inputs.moved[i].velocity;
    l.a1 = inputs.moved[i].acceleration;
  }
  if (s.live_rates != inputs.payout_rate) s.live_rates = inputs.payout_rate;
  s.live_t0 = state->time;
  s.live_t1 = t_end;
  s.live_active = !s.live.empty();
  // The flow override.
  if (inputs.uniform_flow) {
    s.flow = inputs.uniform_flow;
    if (s.profile != inputs.flow_depth_factor) s.profile = inputs.flow_depth_factor;
    if (!s.override_set) {
      Impl* self = &s;
      s.problem->SetFlowOverride([self](const Vector3d& p, double) {
        Vector3d u;
        self->FlowAt(p, &u);
        return u;
      });
      s.override_set = true;
    }
  } else if (s.override_set) {
    s.problem->SetFlowOverride({});
    s.override_set = false;
  }
  while (t_end - state->time > kWholeStep * s.dt) {
    // Equal sub-steps of at most Δt over what remains (no sliver of a last step).
    const double remaining = t_end - state->time;
    const double count = std::ceil(remaining / s.dt - kWholeStep);
    StepReport r = s.StepImpl(state, count > 1.0 ? remaining / count : remaining);
    total.substeps += r.substeps;
    total.iterations += r.iterations;
    total.reductions += r.reductions;
    if (!r.messages.empty()) {
      total.messages.insert(total.messages.end(), r.messages.begin(), r.messages.end());
    }
    total.time = state->time;
    if (r.failed()) {
      total.status = SolveStatus::kFailed;
      break;
    }
    total.dt = r.dt;
    total.residual = r.residual;
  }
  s.live_active = false;
  return total;
}

const model::Model& Stepper::model() const { return *impl_->model; }
const DynamicOptions& Stepper::options() const { return impl_->options; }
const NodalMass& Stepper::mass() const { return impl_->mass; }
double Stepper::time_step() const { return impl_->dt; }
double Stepper::time_step_limit() const { return impl_->dt_limit; }

double Stepper::EstimateTimeStep(const model::State& state) {
  double est = 0.0;
  if (!impl_->EstimateAt(state, &est)) return 0.0;
  return est;
}

std::vector<Reaction> Stepper::Reactions(const model::State& state) {
  Impl& s = *impl_;
  std::vector<Reaction> out;
  VectorXd r = VectorXd::Zero(s.n);
  VectorXd xs = state.positions, vs = state.velocities;
  // The Maxwell tensions of `state` (Forces at h = 0 takes them from visc_start; the next
  // step resets visc_start from its own start state).
  if (state.viscous_tensions.size() == s.ne) {
    s.visc_start = state.viscous_tensions;
  } else {
    s.visc_start.setZero(s.ne);
  }
  if (!s.Forces(state.time, 0.0, xs, vs, &r, true)) return out;
  if (state.accelerations.size() == s.n) {
    for (int i = 0; i < s.model->node_count(); ++i) {
      r.segment<3>(3 * i) -=
          s.mass.blocks[static_cast<std::size_t>(i)] * state.accelerations.segment<3>(3 * i);
    }
  }
  return s.problem->Reactions(r);
}

double Stepper::KineticEnergy(const model::State& state) const {
  const Impl& s = *impl_;
  double e = 0.0;
  const int nn = s.model->node_count();
  for (int i = 0; i < nn; ++i) {
    const Vector3d vi = state.velocities.segment<3>(3 * i);
    e += 0.5 * vi.dot(s.mass.blocks[static_cast<std::size_t>(i)] * vi);
  }
  return e;
}

double Stepper::ElasticEnergy(const model::State& state) const {
  const Impl& s = *impl_;
  double e = 0.0;
  constexpr int kIntervals = 32;
  for (int el = 0; el < s.ne; ++el) {
    const Impl::ElementInfo& info = s.elements[static_cast<std::size_t>(el)];
    if (!info.straight || !state.active[static_cast<std::size_t>(el)]) continue;
    const double l0 = state.unstretched_lengths[el];
    if (!(l0 > 0.0)) continue;
    const double l =
        (state.positions.segment<3>(3 * info.b) - state.positions.segment<3>(3 * info.a)).norm();
    const double eps = (l - l0) / l0;
    const double hstep = eps / kIntervals;
    double sum = 0.0;
    for (int q = 0; q <= kIntervals; ++q) {
      const double w = (q == 0 || q == kIntervals) ? 1.0 : (q % 2 == 1 ? 4.0 : 2.0);
      sum += w * info.law->Tension(q * hstep, info.compression);
    }
    e += l0 * sum * hstep / 3.0;
  }
  return e;
}

}  // namespace seadyn::solve
