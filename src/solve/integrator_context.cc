#include "seadyn/solve/integrator_context.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "seadyn/physics/time_function.h"
#include "seadyn/solve/integrator.h"

namespace seadyn::solve {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

/// DIM's estimate: the corrector's contraction β h² ω² + γ h ζ at most this, and the step at
/// most this fraction of the Newmark stability limit.
constexpr double kContraction = 0.5;
constexpr double kStabilityFraction = 0.9;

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

/// A component moved by code 1 (from its value x_at, the origin or the limit coordinate),
/// 2 or 3 with amplitude `amp` and the time function's value `fv`, over a step of h.
void MoveComponent(model::MotionCode motion, double amp, double x_at,
                   const physics::TimeFunctionValue& fv, double h, double x0, double v0, double a0,
                   double* x, double* v, double* a) {
  switch (motion) {
    case model::MotionCode::kDisplacement:
    case model::MotionCode::kNone:
      *x = x_at + amp * fv.value;
      *v = amp * fv.rate;
      *a = amp * fv.acceleration;
      break;
    case model::MotionCode::kVelocity:
      *v = amp * fv.value;
      *a = amp * fv.rate;
      *x = x0 + 0.5 * h * (v0 + *v);
      break;
    case model::MotionCode::kAcceleration:
      *a = amp * fv.value;
      *v = v0 + 0.5 * h * (a0 + *a);
      *x = x0 + h * v0 + h * h * (a0 / 3.0 + *a / 6.0);
      break;
  }
}

}  // namespace

// --- Building ---------------------------------------------------------------------------------

bool StepContext::Build(const model::State& start, const DynamicContext& context,
                        Summary* failure) {
  if (!BuildProblem(start, context, failure)) return false;
  CollectElements(start);
  CollectReleaseFactors();
  CollectSbuo();
  const model::Gravity& grav = model->flags.gravity;
  if (!model->fluids.empty() && grav.axis >= 0) {
    surface_height = -grav.sign * model->fluids.front().surface;
  }
  live_index.assign(static_cast<std::size_t>(model->node_count()), -1);
  for (std::size_t i = 0; i < live.size(); ++i) live_index[live[i].node] = static_cast<int>(i);
  if (override_set) InstallFlowOverride();
  accel_floor = 1e-8 * std::max(grav.acceleration, 1e-12);
  return true;
}

bool StepContext::BuildProblem(const model::State& start, const DynamicContext& context,
                               Summary* failure) {
  n = 3 * model->node_count();
  ne = model->element_count();
  StaticContext sc;
  sc.setup_errors = context.setup_errors;
  sc.user_models = context.user_models;
  problem = ForceModel::Create(*model, sub, sc, start, failure);
  if (!problem) return false;
  user_models = context.user_models != nullptr ? context.user_models : model->user_models.get();
  if (user_models != nullptr) user = physics::UserModelEvaluator::Create(*user_models);
  for (VectorXd* vec : {&x0, &v0, &a0, &xt, &vt, &x, &v, &a, &f, &f_prev, &rhs, &delta, &kv, &sums,
                        &elem_force, &rmod}) {
    vec->setZero(n);
  }
  free_before.assign(static_cast<std::size_t>(n), false);
  k = problem->MakeTangentMatrix();
  k.makeCompressed();
  k_valid = false;
  return true;
}

void StepContext::CollectElements(const model::State& start) {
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
}

void StepContext::CollectReleaseFactors() {
  relfac.assign(static_cast<std::size_t>(n), 1.0);
  const model::Gravity& grav = model->flags.gravity;
  for (const model::LimitLocation& loc : model->limit_locations) {
    if (!loc.node.valid() || grav.axis < 0) continue;
    const double rf = model->limits[static_cast<std::size_t>(loc.limit_index)].release_factor;
    relfac[static_cast<std::size_t>(3 * loc.node.index() + grav.axis)] = rf;
  }
}

void StepContext::CollectSbuo() {
  // The SBUO motions (resolved by the subanalysis builder), in this model's components.
  const model::Gravity& grav = model->flags.gravity;
  sbuo.clear();
  for (const model::SurfaceBodyMotion& m : sub.surface_motions) {
    Sbuo s;
    s.component = 3 * m.node + grav.axis;
    s.motion = m.motion;
    s.amplitude = m.amplitude;
    s.coordinate = model->limits[static_cast<std::size_t>(m.limit)].coordinate;
    s.up = -grav.sign;
    s.time_function = m.time_function;
    sbuo.push_back(s);
  }
}

// --- Mass and flow ----------------------------------------------------------------------------

bool StepContext::ComputeMass(const model::State& state, std::string* msg) {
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
  mass_inverse.assign(static_cast<std::size_t>(model->node_count()), Matrix3d::Zero());
  block_mass = options.mass.kind != MassMatrixKind::kLumpedDiagonal;
  InvertMass();
  return true;
}

void StepContext::InvertMass() {
  const int nn = model->node_count();
  for (int i = 0; i < nn; ++i) {
    const Matrix3d& b = mass.blocks[static_cast<std::size_t>(i)];
    if (block_mass) {
      mass_inverse[i] = std::abs(b.determinant()) > 0.0 ? Matrix3d(b.inverse()) : Matrix3d::Zero();
    } else {
      for (int j = 0; j < 3; ++j) mass_inverse[i](j, j) = b(j, j) > 0.0 ? 1.0 / b(j, j) : 0.0;
    }
  }
}

void StepContext::ApplyMinv(const VectorXd& force, VectorXd* acc) const {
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

void StepContext::FlowAt(const Vector3d& p, Vector3d* u) const {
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

void StepContext::InstallFlowOverride() {
  problem->SetFlowOverride([this](const Vector3d& p, double) {
    Vector3d u;
    FlowAt(p, &u);
    return u;
  });
}

// --- Forces -----------------------------------------------------------------------------------

bool StepContext::Forces(double t, double h, const VectorXd& xs, const VectorXd& vs, VectorXd* out,
                         bool rayleigh_k) {
  problem->SetKinematics(&vs, t);
  LoadFactors lf;
  if (!problem->TimeFactors(t, &lf, &why)) return false;
  if (!problem->Residual(lf, xs, out, &why)) return false;
  if (any_damping) AddMaterialDamping(h, xs, vs, out);
  AddRayleighDamping(vs, out, rayleigh_k);
  if (!out->allFinite()) {
    why = "a nodal force is not finite";
    return false;
  }
  return true;
}

void StepContext::AddMaterialDamping(double h, const VectorXd& xs, const VectorXd& vs,
                                     VectorXd* out) {
  // Material damping (6.13 note 4) on the straight, active, taut (or compressive) elements.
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

void StepContext::AddRayleighDamping(const VectorXd& vs, VectorXd* out, bool rayleigh_k) {
  const DofMap& dofs = problem->dofs();
  if (options.mass_damping != 0.0) {
    if (!block_mass) {
      for (int c : dofs.free_components())
        (*out)[c] -= options.mass_damping * mass.diagonal[c] * vs[c];
    } else {
      for (int c : dofs.free_components()) {
        const int i = c / 3, j = c % 3;
        (*out)[c] -= options.mass_damping * mass.blocks[i].row(j).dot(vs.segment<3>(3 * i));
      }
    }
  }
  if (options.stiffness_damping != 0.0 && rayleigh_k && k_valid) {
    SymmetricProduct(k, vs, &kv);
    for (int c : dofs.free_components()) (*out)[c] -= options.stiffness_damping * kv[c];
  }
}

bool StepContext::TangentAt(const VectorXd& xs) {
  if (!problem->Tangent(1.0, xs, TangentOptions{}, &k, &why)) return false;
  k_valid = true;
  return true;
}

// --- Prescribed motion ------------------------------------------------------------------------

void StepContext::SetPrescribed(double t1, double h) {
  SetMovePrescribed(t1, h);
  if (live_active) SetLivePrescribed(t1);
  SetSbuoPrescribed(t1, h);
}

void StepContext::SetMovePrescribed(double t1, double h) {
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
    MoveComponent(p.motion, p.amplitude, origins[c], fv, h, x0[c], v0[c], a0[c], &x[c], &v[c],
                  &a[c]);
  }
}

void StepContext::SetLivePrescribed(double t1) {
  // Quintic Hermite over the AdvanceTo interval.
  const double span = live_t1 - live_t0;
  const double s = span > 0.0 ? std::clamp((t1 - live_t0) / span, 0.0, 1.0) : 1.0;
  for (const Live& m : live) {
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * m.node + j;
      if (span > 0.0 && s < 1.0 - kWholeStep) {
        Quintic(m.p0[j], m.v0[j], m.a0[j], m.p1[j], m.v1[j], m.a1[j], span, s, &x[c], &v[c], &a[c]);
      } else {
        x[c] = m.p1[j];
        v[c] = m.v1[j];
        a[c] = m.a1[j];
      }
    }
  }
}

void StepContext::SetSbuoPrescribed(double t1, double h) {
  // A held body's vertical component follows its motion.
  for (const Sbuo& s : sbuo) {
    const int c = s.component;
    if (problem->dofs().is_free(c) || problem->is_prescribed(c)) continue;
    physics::TimeFunctionValue fv{1, 0, 0};
    if (s.time_function >= 0) {
      physics::EvaluateTimeFunction(model->time_functions[s.time_function], t1, user.get(), &fv);
    }
    MoveComponent(s.motion, s.up * s.amplitude, s.coordinate, fv, h, x0[c], v0[c], a0[c], &x[c],
                  &v[c], &a[c]);
  }
}

// --- Step pieces ------------------------------------------------------------------------------

void StepContext::Predict(double h) {
  const double beta = options.beta, gamma = options.gamma;
  for (int c : problem->dofs().free_components()) {
    xt[c] = x0[c] + h * v0[c] + h * h * (0.5 - beta) * a0[c];
    vt[c] = v0[c] + h * (1.0 - gamma) * a0[c];
    a[c] = a0[c];
  }
}

void StepContext::FromAccelerations(double h) {
  const double bh2 = options.beta * h * h, gh = options.gamma * h;
  for (int c : problem->dofs().free_components()) {
    x[c] = xt[c] + bh2 * a[c];
    v[c] = vt[c] + gh * a[c];
  }
}

double StepContext::DNorm(const VectorXd& corr) const {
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
  if (options.displacement_norm == model::DisplacementNormForm::kRelativeToIncrement) {
    const double floor = nf * (1e-10 * length_ref) * (1e-10 * length_ref);
    return std::sqrt(num / std::max(den, floor));
  }
  return std::sqrt(num / nf);
}

void StepContext::StoreStartLengths(const VectorXd& xs) {
  for (int e = 0; e < ne; ++e) {
    const ElementInfo& info = elements[static_cast<std::size_t>(e)];
    length_start[e] = (xs.segment<3>(3 * info.b) - xs.segment<3>(3 * info.a)).norm();
  }
}

bool StepContext::EstimateStep(const model::State& state, double factor, double* est) {
  // Forces at the state (for the drag damping), then the tangent and Gershgorin bounds.
  x = state.positions;
  v = state.velocities;
  if (!Forces(state.time, 0.0, x, v, &f, false)) return false;
  if (!TangentAt(x)) return false;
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
    zeta = std::max(
        zeta, (cd[c] + rhs[c] + options.stiffness_damping * sums[c]) / m + options.mass_damping);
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
  *est = h * factor;
  return true;
}

bool StepContext::StartAccelerations(model::State* state) {
  x = state->positions;
  v = state->velocities;
  a.setZero();
  x0 = x;
  v0 = v;
  a0 = a;
  StoreStartLengths(x);
  SetPrescribed(state->time, 0.0);
  if (options.stiffness_damping != 0.0 && !TangentAt(x)) return false;
  if (!Forces(state->time, 0.0, x, v, &f, true)) return false;
  ApplyMinv(f, &a);
  f_prev = f;
  state->positions = x;
  state->velocities = v;
  state->accelerations = a;
  return true;
}

}  // namespace seadyn::solve
