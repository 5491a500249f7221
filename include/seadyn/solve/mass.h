#pragma once
/// \file
/// The nodal mass of a model in a State: structural mass of the line elements and bodies plus
/// their added mass (User's Manual sections 2, 3, 6.4-6.6, 6.13; doc/readings.md). Shared
/// by the time-domain integrators (DYN, TSSS with payout) and MODE.
///
/// Readings (doc/readings.md):
///  - Line element e of unstretched length l0 (State::unstretched_lengths), material with G3,
///    DIAM d, reference medium MED and CAMC: structural mass (G3 + γ_MED·πd²/4)/g per unit
///    unstretched length (model::LineMassPerLength), added mass CAMC·ρ_j·πd²/4 per unit
///    unstretched length (model::LineAddedMassPerLength), ρ_j the density of the element's
///    own medium MEDIUM (an element stays in its medium, 6.6 word 11). Unstretched length for
///    both: the displaced volume is the one buoyancy uses (γ·πd²/4 per unstretched length).
///    Half of each to each end node. Inactive elements (State::active false) carry no mass.
///    Catenary elements (KOMP −1) are lumped the same way (section 3: "only approximate mass
///    relations are provided").
///  - Line added mass acts normal to the element only. The manual's MODE (section 3) uses "only
///    a diagonal mass matrix ... and no correction is made for the lack of a tangential added
///    mass on the cable elements": a diagonal mass cannot carry a direction, so the default
///    kLumpedDiagonal applies the element's added mass in all three directions (m_s + m_a)·l0/2
///    per end. kLumpedBlock makes the correction: per end m_s·l0/2·I + m_a·l0/2·(I − t tᵀ), t
///    the unit direction of the element at the State's positions (a zero-length element, whose
///    direction is undefined, gets the isotropic added mass). kConsistent (MODE) uses the
///    linear-interpolation consistent matrix of each element, (l0/6)·[[2M, M], [M, 2M]] with
///    M = m_s·I + m_a·(I − t tᵀ).
///  - Body (BLOC at a node, BODY with ADM, DBU, BLEN, BAMC, MEDMB): structural mass
///    (γ_MEDMB·V − ADM)/g (model::BodyMass; V = πD³/6 sphere, πD²/4·BLEN cylinder), added mass
///    BAMC·ρ_j·V with j the fluid at the node's position in the State (model::BodyAddedMass).
///    Spheres: isotropic in every option. In-line cylinders: isotropic in kLumpedDiagonal; normal
///    to the cylinder's axis (the attached elements, 6.4 note 1; model::CylinderAxisElements)
///    in kLumpedBlock and kConsistent. Bodies are always lumped at their node (also in
///    kConsistent). Rigid bodies (mooring buoys, ships: master/slave, BMOM) are not modelled
///    here (no solver supports them in dynamics, sections 3 and 6.4 note 5): a body location at
///    a mooring-buoy master gets its translational mass at that node like a lumped body; angle
///    and slave nodes get what their elements give (slaves) or nothing (angle nodes).
///  - Masses are weights over g = GRAV (model.flags.gravity.acceleration); with g = 0 (IDIR 0
///    and no GRAV) every mass is zero (model::LineMassPerLength), which MODE and DYN report.
///    A problem without gravity loading but with mass gives IDIR 0 and GRAV (the reader warns
///    that GRAV is ignored for the loads; it still converts weights to masses).
///  - Units: F T² / L (mass), node-index order (0-based, deck node number − 1).
///
/// Allocation: ComputeNodalMass allocates; Update does not (same model topology: node and
/// element counts, element end nodes, body locations).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "seadyn/model/model.h"
#include "seadyn/model/state.h"

namespace seadyn::solve {

/// How the mass is formed (see the file comment).
enum class MassMatrixKind {
  /// The manual's diagonal lumped mass, added mass of lines and bodies isotropic (default).
  kLumpedDiagonal,
  /// Lumped 3×3 node blocks, line added mass normal to the elements only.
  kLumpedBlock,
  /// Consistent element mass (sparse, 3NN × 3NN), line added mass normal only; bodies lumped.
  kConsistent,
};

struct MassOptions {
  MassMatrixKind kind = MassMatrixKind::kLumpedDiagonal;
  /// Include the fluid added mass (lines: CAMC, bodies: BAMC). False: structural mass only.
  bool added_mass = true;

  /// Always true at present (every combination is valid); kept for the options convention.
  bool IsValid(std::string* why = nullptr) const;
};

/// The nodal mass. For kLumpedDiagonal and kLumpedBlock the mass matrix is block diagonal:
/// `blocks`. For kConsistent `blocks` holds the lumped (row-sum) blocks and `consistent` the
/// full sparse matrix.
struct NodalMass {
  MassMatrixKind kind = MassMatrixKind::kLumpedDiagonal;
  /// NN blocks (F T²/L): node i's 3×3 mass (symmetric). Diagonal for kLumpedDiagonal. For
  /// kConsistent: the lumped counterpart (each element's consistent rows summed onto the node),
  /// so that diagonal() and the totals mean the same for every kind.
  std::vector<Eigen::Matrix3d> blocks;
  /// 3NN: the diagonal of `blocks` (component c = 3i + j), the vector a diagonal-mass
  /// integrator uses.
  Eigen::VectorXd diagonal;
  /// kConsistent only: the 3NN × 3NN consistent mass, both triangles stored, column-major,
  /// pattern = node blocks + one off-diagonal block per element (fixed for a topology). Empty
  /// (0 × 0) for the lumped kinds.
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> consistent;
  /// NN: the structural (dry) mass lumped at each node (F T²/L), scalar.
  Eigen::VectorXd structural;
  /// NN: the added mass lumped at each node (F T²/L), scalar: its magnitude in a direction
  /// normal to the lines (the isotropic amount of kLumpedDiagonal).
  Eigen::VectorXd added;

  int node_count() const { return static_cast<int>(blocks.size()); }
  /// Σ structural: Σ over active elements of m_s·l0 plus Σ over body locations of the body
  /// masses.
  double TotalStructural() const { return structural.sum(); }
  /// Σ added.
  double TotalAdded() const { return added.sum(); }
};

/// The nodal mass of `model` in `state` (positions for element directions and the bodies'
/// fluids, unstretched lengths, active flags). Allocates. The state must have the model's
/// sizes (3NN positions, NE unstretched lengths and active flags); otherwise the result has
/// zero nodes (node_count() == 0).
NodalMass ComputeNodalMass(const model::Model& model, const model::State& state,
                           const MassOptions& options);

/// Recomputes `mass` (made by ComputeNodalMass for this model's topology with the same
/// options) in place for a new `state`: new unstretched lengths (payout), active flags,
/// positions. No allocation. Returns false and leaves `mass` unchanged when the sizes or the
/// kind do not match (the topology changed: call ComputeNodalMass again).
bool Update(const model::Model& model, const model::State& state, const MassOptions& options,
            NodalMass* mass);

/// The structural mass of element `e` (0-based) in `state`: m_s·l0 (F T²/L); 0 when inactive.
double ElementStructuralMass(const model::Model& model, const model::State& state, int e);
/// The added mass of element `e` (0-based) in `state`: CAMC·ρ·πd²/4·l0 (F T²/L), its medium's
/// ρ; 0 when inactive.
double ElementAddedMass(const model::Model& model, const model::State& state, int e);

}  // namespace seadyn::solve
