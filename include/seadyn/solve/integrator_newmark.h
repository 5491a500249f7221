#pragma once
/// \file
/// What the two implicit Newmark integrators share (integrator_newmark_rfb.cc,
/// integrator_newmark_iterated.cc): the effective tangent
/// K* = (1 + α)(K_T + (γ/(βΔt))C) + M/(βΔt²), its LDLᵀ factorisation, the HHT dynamic residual
/// and the Newmark correction.

#include <array>
#include <memory>
#include <vector>

#include "seadyn/solve/force_model.h"
#include "seadyn/solve/integrator.h"
#include "seadyn/solve/sparse_solver.h"

namespace seadyn::solve {

class NewmarkIntegrator : public Integrator {
 public:
  /// K*'s pattern (K_T's), its ordering and the slots of the mass and damping blocks.
  void Prepare(const StepContext& context) override;
  void Invalidate() override { factorized_ = false; }

 protected:
  /// The predictor, K_T there when `refactor` or the Rayleigh term needs it, the forces there
  /// and, when `refactor`, K* factorised. False with `*stop` when the trial ends here.
  bool Begin(double h, double t1, bool refactor, StepContext* context, TrialOutcome* stop);
  /// Factorises K* for a step of h. False with `context->why` on a failed pivot.
  bool AssembleEffective(double h, StepContext* context);
  /// rhs = (1 + α)f − α f_prev − M a on the free components, 0 elsewhere.
  void DynamicResidual(StepContext* context) const;
  /// x += δ, a += δ/(βh²), v += γhδ/(βh²) on the free components; the largest |δ| (L).
  double Correct(double h, StepContext* context) const;

  std::unique_ptr<SparseSolver> solver_;
  bool factorized_ = false;
  double factor_h_ = 0.0;  ///< the Δt K* was factorised for (T)

 private:
  /// Slots in the value array of K* of an element's blocks: both diagonal blocks (lower
  /// triangles) and the off-diagonal one (rows of the higher node, columns of the lower).
  struct ElementSlots {
    std::array<int, 6> da{};
    std::array<int, 6> db{};
    std::array<int, 9> off{};
  };
  void BuildSlots(const StepContext& context);
  void AddElementDamping(double w, double cfac, const StepContext& context, double* ev) const;

  SparseMatrix keff_;
  std::vector<std::array<int, 6>> node_slots_;  ///< lower triangle of each node's block
  std::vector<int> diag_slot_;                  ///< per component
  std::vector<ElementSlots> element_slots_;
};

}  // namespace seadyn::solve
