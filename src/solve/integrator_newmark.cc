#include "seadyn/solve/integrator_newmark.h"

#include <algorithm>
#include <cmath>

#include "seadyn/solve/integrator_context.h"

namespace seadyn::solve {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Position of entry (row, col), row ≥ col, in the value array of a compressed lower-triangle
/// matrix, or −1.
int Slot(const SparseMatrix& k, int row, int col) {
  const int* inner = k.innerIndexPtr();
  const int* b = inner + k.outerIndexPtr()[col];
  const int* e = inner + k.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(b, e, row);
  return (it != e && *it == row) ? static_cast<int>(it - inner) : -1;
}

}  // namespace

void NewmarkIntegrator::Prepare(const StepContext& context) {
  keff_ = context.k;
  // Negative pivots accepted (as the Newmark effective matrix may have them); a zero or
  // relatively negligible pivot fails (sparse_solver.h).
  solver_ = std::make_unique<SparseSolver>(PivotPolicy::kIndefinite);
  solver_->Analyze(keff_);
  factorized_ = false;
  BuildSlots(context);
}

void NewmarkIntegrator::BuildSlots(const StepContext& context) {
  const SparseMatrix& k = context.k;
  const int nn = context.model->node_count();
  node_slots_.assign(static_cast<std::size_t>(nn), {});
  diag_slot_.assign(static_cast<std::size_t>(context.n), -1);
  for (int i = 0; i < nn; ++i) {
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) node_slots_[i][q++] = Slot(k, 3 * i + r, 3 * i + c);
    }
    for (int r = 0; r < 3; ++r) diag_slot_[3 * i + r] = Slot(k, 3 * i + r, 3 * i + r);
  }
  element_slots_.assign(context.elements.size(), {});
  for (std::size_t el = 0; el < context.elements.size(); ++el) {
    const StepContext::ElementInfo& e = context.elements[el];
    ElementSlots& s = element_slots_[el];
    if (e.a == e.b) continue;
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c) {
        s.da[q] = Slot(k, 3 * e.a + r, 3 * e.a + c);
        s.db[q] = Slot(k, 3 * e.b + r, 3 * e.b + c);
        ++q;
      }
    }
    const int hi = std::max(e.a, e.b), lo = std::min(e.a, e.b);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) s.off[3 * r + c] = Slot(k, 3 * hi + r, 3 * lo + c);
    }
  }
}

bool NewmarkIntegrator::Begin(double h, double t1, bool refactor, StepContext* context,
                              TrialOutcome* stop) {
  StepContext& c = *context;
  c.Predict(h);
  c.FromAccelerations(h);
  // Tangent at the predictor (also the Rayleigh K of the step).
  if ((refactor || c.options.stiffness_damping != 0.0) && !c.TangentAt(c.x)) {
    *stop = TrialOutcome::kFailed;
    return false;
  }
  if (!c.Forces(t1, h, c.x, c.v, &c.f, true)) {
    *stop = TrialOutcome::kDiverged;
    return false;
  }
  if (refactor && !AssembleEffective(h, context)) {
    *stop = TrialOutcome::kFailed;
    return false;
  }
  return true;
}

bool NewmarkIntegrator::AssembleEffective(double h, StepContext* context) {
  StepContext& ctx = *context;
  const DynamicOptions& o = ctx.options;
  const double w = 1.0 + o.alpha;
  const double cfac = o.gamma / (o.beta * h);
  const double kscale = w * (1.0 + cfac * o.stiffness_damping);
  const double mscale = 1.0 / (o.beta * h * h) + w * cfac * o.mass_damping;
  const int nnz = static_cast<int>(ctx.k.nonZeros());
  const double* kv = ctx.k.valuePtr();
  double* ev = keff_.valuePtr();
  for (int q = 0; q < nnz; ++q) ev[q] = kscale * kv[q];
  const DofMap& dofs = ctx.problem->dofs();
  // Constrained components: identity rows (k has 1 on their diagonal).
  for (int c = 0; c < ctx.n; ++c) {
    if (!dofs.is_free(c)) ev[diag_slot_[c]] = 1.0;
  }
  const int nn = ctx.model->node_count();
  for (int i = 0; i < nn; ++i) {
    const Matrix3d& mb = ctx.mass.blocks[static_cast<std::size_t>(i)];
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c, ++q) {
        const int cr = 3 * i + r, cc = 3 * i + c;
        if (!dofs.is_free(cr) || !dofs.is_free(cc)) continue;
        ev[node_slots_[i][q]] += mscale * mb(r, c);
      }
    }
  }
  // The drag's (and the bodies', the seabed's) damping matrix, its element blocks whole.
  ctx.problem->AddDampingMatrix(w * cfac, &keff_);
  if (ctx.any_damping) AddElementDamping(w, cfac, ctx, ev);
  const FactorResult factor = solver_->Factorize(keff_);
  if (!factor.ok()) {
    ctx.why = DecompositionFailedMessage(std::max(factor.component, 0));
    factorized_ = false;
    return false;
  }
  factorized_ = true;
  factor_h_ = h;
  return true;
}

void NewmarkIntegrator::AddElementDamping(double w, double cfac, const StepContext& ctx,
                                          double* ev) const {
  // The Kelvin dashpots' (γ/(βΔt))·CA1/l0 and the Maxwell branches' dT_v/dl along each element.
  const DofMap& dofs = ctx.problem->dofs();
  for (int e = 0; e < ctx.ne; ++e) {
    const StepContext::ElementInfo& info = ctx.elements[static_cast<std::size_t>(e)];
    const ElementSlots& slots = element_slots_[static_cast<std::size_t>(e)];
    const double coef = w * (cfac * ctx.damp_coef[e] + ctx.damp_stiff[e]);
    if (coef == 0.0 || info.a == info.b) continue;
    const Vector3d& nd = ctx.damp_dir[static_cast<std::size_t>(e)];
    const Matrix3d blk = coef * nd * nd.transpose();
    int q = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c <= r; ++c, ++q) {
        if (dofs.is_free(3 * info.a + r) && dofs.is_free(3 * info.a + c)) {
          ev[slots.da[q]] += blk(r, c);
        }
        if (dofs.is_free(3 * info.b + r) && dofs.is_free(3 * info.b + c)) {
          ev[slots.db[q]] += blk(r, c);
        }
      }
    }
    const int hi = std::max(info.a, info.b), lo = std::min(info.a, info.b);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (dofs.is_free(3 * hi + r) && dofs.is_free(3 * lo + c) && slots.off[3 * r + c] >= 0) {
          ev[slots.off[3 * r + c]] -= blk(r, c);
        }
      }
    }
  }
}

void NewmarkIntegrator::DynamicResidual(StepContext* context) const {
  StepContext& ctx = *context;
  const double alpha = ctx.options.alpha;
  const double w = 1.0 + alpha;
  const DofMap& dofs = ctx.problem->dofs();
  ctx.rhs.setZero();
  if (!ctx.block_mass) {
    for (int c : dofs.free_components()) {
      ctx.rhs[c] = w * ctx.f[c] - alpha * ctx.f_prev[c] - ctx.mass.diagonal[c] * ctx.a[c];
    }
  } else {
    for (int c : dofs.free_components()) {
      const int i = c / 3, j = c % 3;
      ctx.rhs[c] = w * ctx.f[c] - alpha * ctx.f_prev[c] -
                   ctx.mass.blocks[i].row(j).dot(ctx.a.segment<3>(3 * i));
    }
  }
}

double NewmarkIntegrator::Correct(double h, StepContext* context) const {
  StepContext& ctx = *context;
  const double bh2 = ctx.options.beta * h * h, gh = ctx.options.gamma * h;
  double dmax = 0.0;
  for (int c : ctx.problem->dofs().free_components()) {
    ctx.x[c] += ctx.delta[c];
    ctx.a[c] += ctx.delta[c] / bh2;
    ctx.v[c] += gh * ctx.delta[c] / bh2;
    dmax = std::max(dmax, std::abs(ctx.delta[c]));
  }
  return dmax;
}

}  // namespace seadyn::solve
