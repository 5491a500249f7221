// MODE: natural frequencies and mode shapes about the current state (see mode.h).

#include "seadyn/analysis/mode.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include "seadyn/physics/rotation.h"
#include "seadyn/solve/force_model.h"
#include "seadyn/solve/sparse_solver.h"

namespace seadyn::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
using SparseMatrix = solve::SparseMatrix;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string ComponentName(int c) {
  return "NODE " + std::to_string(c / 3 + 1) + " COMPONENT " + std::string(1, "XYZ"[c % 3]);
}

// (K − σM)⁻¹ for Spectra's shift-and-invert mode: the sparse LDLᵀ of solve/sparse_solver.h's
// ordering. K and M are full symmetric (both triangles); the factorisation reads the lower one.
class ShiftInvertOp {
 public:
  using Scalar = double;

  ShiftInvertOp(const SparseMatrix& k, const SparseMatrix& m) : k_(k), m_(m) {}

  Eigen::Index rows() const { return k_.rows(); }
  Eigen::Index cols() const { return k_.cols(); }

  void set_shift(const double& sigma) {
    const SparseMatrix a = k_ - sigma * m_;
    ldlt_.compute(a);
    ok_ = ldlt_.info() == Eigen::Success;
    if (ok_) {
      // A zero pivot (σ an eigenvalue, or a singular K − σM) is not an Eigen failure.
      const Eigen::VectorXd d = ldlt_.vectorD();
      const double dmax = d.cwiseAbs().maxCoeff();
      ok_ = d.allFinite() && d.cwiseAbs().minCoeff() > 1e-14 * dmax;
    }
  }

  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, k_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, k_.rows());
    if (!ok_) {
      y.setZero();
      return;
    }
    y = ldlt_.solve(x);
  }

  bool ok() const { return ok_; }

 private:
  const SparseMatrix& k_;
  const SparseMatrix& m_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, solve::NodeAmdOrdering<int>> ldlt_;
  bool ok_ = false;
};

struct Eigenpairs {
  Eigen::VectorXd values;   // as calculated
  Eigen::MatrixXd vectors;  // n × nev, columns
  int iterations = 1;
  std::string error;  // empty: success
};

Eigenpairs SolveDense(const SparseMatrix& k, const SparseMatrix& m, bool diagonal_mass, int nev) {
  Eigenpairs out;
  const Eigen::MatrixXd kd(k);
  if (diagonal_mass) {
    // M = D diagonal: the standard problem D^-1/2 K D^-1/2 y = λ y, φ = D^-1/2 y.
    const Eigen::VectorXd s = Eigen::VectorXd(m.diagonal()).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd a = s.asDiagonal() * kd * s.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
    if (es.info() != Eigen::Success) {
      out.error = "THE DENSE EIGENSOLVER DID NOT CONVERGE";
      return out;
    }
    out.values = es.eigenvalues().head(nev);
    out.vectors = s.asDiagonal() * es.eigenvectors().leftCols(nev);
    return out;
  }
  const Eigen::MatrixXd md(m);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
      kd, md, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) {
    out.error =
        "THE MASS MATRIX IS NOT POSITIVE DEFINITE OR THE DENSE EIGENSOLVER DID NOT "
        "CONVERGE";
    return out;
  }
  out.values = es.eigenvalues().head(nev);
  out.vectors = es.eigenvectors().leftCols(nev);
  return out;
}

Eigenpairs SolveSparse(const SparseMatrix& k, const SparseMatrix& m, int nev,
                       const ModeContext& context) {
  Eigenpairs out;
  const int n = static_cast<int>(k.rows());
  double scale = k.diagonal().sum() / m.diagonal().sum();
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;
  // A small negative shift: K − σM is positive definite for a stable state even when K is
  // singular (a mechanism), and the wanted lowest modes are the ones nearest σ.
  const double sigma = -1e-9 * scale;
  ShiftInvertOp op(k, m);
  Spectra::SparseSymMatProd<double> bop(m);
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, nev, ncv, sigma);
  if (!op.ok()) {
    out.error = "K - SIGMA M IS SINGULAR AT SIGMA = " + Fmt("%.6g", sigma);
    return out;
  }
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, context.max_restarts, context.tolerance,
               Spectra::SortRule::SmallestAlge);
  out.iterations = static_cast<int>(eigs.num_iterations());
  if (eigs.info() != Spectra::CompInfo::Successful) {
    out.error = "THE LANCZOS ITERATION DID NOT CONVERGE IN " +
                std::to_string(context.max_restarts) + " RESTARTS";
    return out;
  }
  out.values = eigs.eigenvalues();
  out.vectors = eigs.eigenvectors();
  return out;
}

/// K_T on the free components (full symmetric, from K_T's lower triangle).
SparseMatrix ReducedStiffness(const SparseMatrix& kt, const solve::DofMap& dofs) {
  const int n = dofs.free_count();
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(static_cast<std::size_t>(2 * kt.nonZeros()));
  for (int col = 0; col < kt.outerSize(); ++col) {
    const int ec = dofs.equation(col);
    if (ec < 0) continue;
    for (SparseMatrix::InnerIterator it(kt, col); it; ++it) {
      const int er = dofs.equation(static_cast<int>(it.row()));
      if (er < 0 || it.row() < col) continue;  // lower triangle only
      t.emplace_back(er, ec, it.value());
      if (er != ec) t.emplace_back(ec, er, it.value());
    }
  }
  SparseMatrix k(n, n);
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

/// The rigid bodies' mass in the free components (triplets into `t`): each slave's lumped
/// block M_s through its kinematics T_s = [I, G_s] (M_s on the position node, M_s·G_s coupling
/// it to the angle node, G_sᵀ·M_s·G_s on the angle node), and each mooring buoy's BMOM about
/// its centre as Jᵀ·I·J on the angle node (J the rotation vector's left Jacobian; a sphere's
/// inertia is isotropic). The slaves' G_s are the force model's at the last tangent.
/// A ship's mass ρ∇ (its displacement, SDSP or the table ship's, in FLUI record 1's water).
double ShipMass(const model::Model& model, const model::Ship& ship) {
  double volume = ship.displacement;
  if (!(volume > 0.0) && ship.load_table >= 0) {
    volume =
        model.ship_load_tables[static_cast<std::size_t>(ship.load_table)].particulars.displacement *
        std::pow(ship.length_factor, 3);
  }
  const double g = model.flags.gravity.acceleration;
  if (model.fluids.empty() || !(g > 0.0)) return 0.0;
  return volume * model.fluids.front().specific_weight / g;
}

/// MODE needs a ship's mass and, for each free angle, its moment of inertia: a message naming
/// what is missing, or empty.
std::string ShipMassMissing(const model::Model& model, const solve::DofMap& dofs) {
  static const char* const kAxis[] = {"X", "Y", "Z"};
  for (const model::RigidBody& rb : model.rigid_bodies) {
    if (rb.ship_index < 0) continue;
    const model::Ship& ship = model.ships[static_cast<std::size_t>(rb.ship_index)];
    const std::string name = "THE SHIP AT NODE " + std::to_string(rb.position_node.number);
    bool position_free = false;
    bool angle_free = false;
    for (int j = 0; j < 3; ++j) {
      position_free = position_free || dofs.is_free(3 * rb.position_node.index() + j);
      angle_free = angle_free || dofs.is_free(3 * rb.angle_node.index() + j);
    }
    if (position_free && !(ShipMass(model, ship) > 0.0)) {
      return name +
             " HAS NO MASS: MODE takes it from its displacement (SHIP word 13, SDSP) in "
             "the water of FLUI record 1";
    }
    for (int j = 0; j < 3 && angle_free; ++j) {
      if (!dofs.is_free(3 * rb.angle_node.index() + j)) continue;
      const int axis = model.flags.gravity.axis;
      // The up component turns it in yaw, the others in roll and pitch.
      const bool yaw = j == axis;
      const bool missing =
          yaw ? !(ship.inertia[2] > 0.0) : !(ship.inertia[0] > 0.0 && ship.inertia[1] > 0.0);
      if (missing) {
        return name + " TURNS FREELY ABOUT " + kAxis[j] + " BUT HAS NO MOMENT OF INERTIA: give " +
               (yaw ? "SHIP word 28 (IZZ, yaw"
                    : "SHIP words 26 and 27 (IXX and IYY, roll and "
                      "pitch") +
               "; F L T^2, doc/extensions.md), or hold that angle (FIX)";
      }
    }
  }
  return {};
}

void AddRigidBodyMass(const model::Model& model, const solve::RigidBodies& rigid,
                      const solve::SurfaceLoads& surface, const Eigen::VectorXd& x,
                      const solve::NodalMass& mass, const solve::DofMap& dofs,
                      std::vector<Eigen::Triplet<double, int>>* t) {
  const auto add_block = [&](int row_node, int col_node, const Eigen::Matrix3d& b) {
    for (int r = 0; r < 3; ++r) {
      const int er = dofs.equation(3 * row_node + r);
      if (er < 0) continue;
      for (int c = 0; c < 3; ++c) {
        const int ec = dofs.equation(3 * col_node + c);
        if (ec >= 0 && b(r, c) != 0.0) t->emplace_back(er, ec, b(r, c));
      }
    }
  };
  for (const solve::RigidBodies::Slave& sl : rigid.slaves()) {
    const solve::RigidBodies::Body& b = rigid.bodies()[static_cast<std::size_t>(sl.body)];
    const Eigen::Matrix3d& ms = mass.blocks[static_cast<std::size_t>(sl.node)];
    const Eigen::Matrix3d& g = sl.jacobian;
    add_block(b.position, b.position, ms);
    add_block(b.position, b.angle, ms * g);
    add_block(b.angle, b.position, g.transpose() * ms);
    add_block(b.angle, b.angle, g.transpose() * ms * g);
  }
  // A ship: its mass ρ∇ on its position and its inertia (local axes) on its angles.
  for (const model::RigidBody& rb : model.rigid_bodies) {
    if (rb.ship_index < 0) continue;
    const model::Ship& ship = model.ships[static_cast<std::size_t>(rb.ship_index)];
    add_block(rb.position_node.index(), rb.position_node.index(),
              ShipMass(model, ship) * Eigen::Matrix3d::Identity());
    const Eigen::Vector3d theta = x.segment<3>(3 * rb.angle_node.index());
    const Eigen::Matrix3d axes = surface.ShipAxes(theta);
    const Eigen::Matrix3d inertia =
        axes * Eigen::Vector3d(ship.inertia[0], ship.inertia[1], ship.inertia[2]).asDiagonal() *
        axes.transpose();
    const Eigen::Matrix3d j = physics::RotationJacobian(theta);
    add_block(rb.angle_node.index(), rb.angle_node.index(), j.transpose() * inertia * j);
  }
  for (const model::RigidBody& rb : model.rigid_bodies) {
    if (rb.body_location_index < 0) continue;
    const model::BodyLocation& bl =
        model.body_locations[static_cast<std::size_t>(rb.body_location_index)];
    const double inertia = model.bodies[static_cast<std::size_t>(bl.body_index)].moment_of_inertia;
    if (inertia == 0.0) continue;
    const Eigen::Matrix3d j = physics::RotationJacobian(x.segment<3>(3 * rb.angle_node.index()));
    add_block(rb.angle_node.index(), rb.angle_node.index(), inertia * j.transpose() * j);
  }
}

/// The mass matrix of `kind` on the free components.
SparseMatrix ReducedMass(const model::Model& model, const solve::NodalMass& mass,
                         const solve::DofMap& dofs, solve::MassMatrixKind kind,
                         const solve::RigidBodies& rigid, const solve::SurfaceLoads& surface,
                         const Eigen::VectorXd& x) {
  const int n = dofs.free_count();
  const bool diagonal_mass = kind == solve::MassMatrixKind::kLumpedDiagonal && rigid.empty();
  std::vector<Eigen::Triplet<double, int>> t;
  AddRigidBodyMass(model, rigid, surface, x, mass, dofs, &t);
  if (kind == solve::MassMatrixKind::kConsistent) {
    for (int col = 0; col < mass.consistent.outerSize(); ++col) {
      const int ec = dofs.equation(col);
      if (ec < 0) continue;
      for (SparseMatrix::InnerIterator it(mass.consistent, col); it; ++it) {
        const int er = dofs.equation(static_cast<int>(it.row()));
        if (er >= 0 && it.value() != 0.0) t.emplace_back(er, ec, it.value());
      }
    }
  } else {
    for (int i = 0; i < model.node_count(); ++i) {
      const Eigen::Matrix3d& b = mass.blocks[static_cast<std::size_t>(i)];
      for (int r = 0; r < 3; ++r) {
        const int er = dofs.equation(3 * i + r);
        if (er < 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int ec = dofs.equation(3 * i + c);
          if (ec >= 0 && (r == c || (!diagonal_mass && b(r, c) != 0.0))) {
            t.emplace_back(er, ec, b(r, c));
          }
        }
      }
    }
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

/// How many modes (of n free components; MSOL asks to print `print_request`) and whether the
/// dense solver computes them.
int ModeCount(const ModeContext& context, int n, int print_request) {
  int nev = context.mode_count;
  if (nev == 0) {
    nev = n <= kAllModesLimit ? n : std::max(kDefaultModeCount, print_request);
  }
  return std::min(nev, n);
}

bool UseDense(const ModeContext& context, int n, int nev) {
  switch (context.solver) {
    case ModeSolver::kAutomatic:
      return n <= kDenseLimit || 3 * nev > n;
    case ModeSolver::kDense:
      return true;
    case ModeSolver::kSparse:
      return nev >= n;  // Lanczos needs nev < n
  }
  return true;
}

/// ‖A‖₁.
double Norm1(const SparseMatrix& a) {
  double best = 0.0;
  for (int col = 0; col < a.outerSize(); ++col) {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(a, col); it; ++it) sum += std::abs(it.value());
    best = std::max(best, sum);
  }
  return best;
}

/// The modes as calculated (reduced K and M, the eigenpairs, the free components of a model of
/// `node_count` nodes); `*worst`: the largest backward error
/// ‖Kφ − λMφ‖ / ((‖K‖₁ + |λ|‖M‖₁)‖φ‖).
std::vector<Mode> ModesOf(const SparseMatrix& k, const SparseMatrix& m, const Eigenpairs& pairs,
                          const std::vector<int>& free, int node_count, double* worst) {
  const int n = static_cast<int>(k.rows());
  const int found = static_cast<int>(pairs.values.size());
  double scale = k.diagonal().sum() / m.diagonal().sum();
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;
  const double knorm = Norm1(k);
  const double mnorm = Norm1(m);
  *worst = 0.0;
  std::vector<Mode> modes(static_cast<std::size_t>(found));
  for (int j = 0; j < found; ++j) {
    Mode& md = modes[static_cast<std::size_t>(j)];
    md.calculated = j + 1;
    Eigen::VectorXd phi = pairs.vectors.col(j);
    const Eigen::VectorXd kphi = k * phi;
    const Eigen::VectorXd mphi = m * phi;
    // The Rayleigh quotient of the computed vector: its error is second order in the vector's,
    // while the eigensolvers' λ is accurate only to about eps·‖M⁻¹K‖ in absolute terms (a
    // cable's axial stiffness is 1e6 times its lateral stiffness: 1e-9 relative on the lowest
    // modes, against 1e-15 with the quotient).
    const double pmp = phi.dot(mphi);
    double lambda = pmp > 0.0 ? phi.dot(kphi) / pmp : pairs.values[j];
    const double denom = (knorm + std::abs(lambda) * mnorm) * phi.norm();
    if (denom > 0.0) *worst = std::max(*worst, (kphi - lambda * mphi).norm() / denom);
    // Round-off around a zero eigenvalue (a mechanism) is taken as zero.
    if (std::abs(lambda) <= 1e-12 * scale) lambda = 0.0;
    md.eigenvalue = lambda;
    md.omega = lambda >= 0.0 ? std::sqrt(lambda) : -std::sqrt(-lambda);
    md.frequency = md.omega / (2.0 * kPi);
    md.period =
        md.omega == 0.0 ? std::numeric_limits<double>::infinity() : 2.0 * kPi / std::abs(md.omega);
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] != 0.0) phi /= phi[imax];
    md.modal_mass = phi.dot(m * phi);
    md.shape = Eigen::VectorXd::Zero(3 * node_count);
    for (int e = 0; e < n; ++e) md.shape[free[static_cast<std::size_t>(e)]] = phi[e];
  }
  return modes;
}

/// The modes into result->modes in MSOL order (result->order), numbered, with a message for
/// each negative eigenvalue.
void ListModes(std::vector<Mode> modes, const std::string& label, ModeResult* result) {
  const int found = static_cast<int>(modes.size());
  std::vector<int> order(static_cast<std::size_t>(found));
  std::iota(order.begin(), order.end(), 0);
  if (result->order == model::ModeOrder::kIncreasingFrequency) {
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return modes[static_cast<std::size_t>(a)].eigenvalue <
             modes[static_cast<std::size_t>(b)].eigenvalue;
    });
  }
  result->modes.reserve(static_cast<std::size_t>(found));
  for (int j : order) {
    result->modes.push_back(std::move(modes[static_cast<std::size_t>(j)]));
    Mode& md = result->modes.back();
    md.number = static_cast<int>(result->modes.size());
    if (md.eigenvalue < 0.0) {
      result->summary.messages.push_back(label + ": MODE " + std::to_string(md.number) +
                                         " HAS NEGATIVE EIGENVALUE " + Fmt("%.6g", md.eigenvalue) +
                                         ": THE STATE IS NOT STABLE");
    }
  }
}

}  // namespace

bool ModeContext::IsValid(std::string* why) const {
  auto bad = [why](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (mode_count < 0) return bad("mode_count must be 0 (automatic) or positive");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return bad("tolerance must be positive");
  if (max_restarts <= 0) return bad("max_restarts must be positive");
  return mass.IsValid(why);
}

ModeResult SolveModes(const model::Model& model, const model::Subanalysis& sub,
                      const ModeContext& context, const model::State& state) {
  ModeResult result;
  result.state = state;
  result.summary.status = solve::SolveStatus::kFailed;
  const std::string label = sub.label.empty() ? "MODE subanalysis" : sub.label;
  auto fail = [&](const std::string& message) {
    result.summary.status = solve::SolveStatus::kFailed;
    result.summary.messages.push_back(label + ": " + message);
    result.modes.clear();
    return result;
  };
  result.order = sub.mode.order;
  result.write_file = sub.mode.write_file;
  std::string why;
  if (!context.IsValid(&why)) return fail(why);
  if (sub.type != model::SaoType::kMode) return fail("NOT A MODE SUBANALYSIS");
  if (!model.flags.dynamics) return fail("PROB JDYN = -1: NO MASS TERMS (MODE NOT ALLOWED)");

  // The structure's tangent from the static problem of the MODE SAO (its FIX, FREE and MOVE
  // records; ForceModel::Create accepts MODE SAOs).
  solve::StaticContext sc;
  sc.setup_errors = context.setup_errors;
  sc.user_models = context.user_models;
  solve::Summary failure;
  std::optional<solve::ForceModel> problem =
      solve::ForceModel::Create(model, sub, sc, state, &failure);
  if (!problem) {
    result.summary = failure;
    result.summary.status = solve::SolveStatus::kFailed;
    return result;
  }
  Eigen::VectorXd x = problem->start_positions();
  problem->ApplyPrescribed(1.0, &x);
  SparseMatrix kt = problem->MakeTangentMatrix();
  if (!problem->Tangent(1.0, x, solve::TangentOptions{}, &kt, &why)) return fail(why);
  result.state.fixity = problem->MakeState(1.0, x).fixity;

  // The mass at the (moved) positions.
  model::State at = state;
  at.positions = x;
  const solve::NodalMass mass = solve::ComputeNodalMass(model, at, context.mass);
  if (mass.node_count() != model.node_count()) return fail("THE STATE DOES NOT FIT THE MODEL");

  // Reduce to the free components.
  const solve::DofMap& dofs = problem->dofs();
  const int n = dofs.free_count();
  result.free_count = n;
  if (n == 0) return fail("NO FREE COMPONENTS: EVERY COMPONENT IS CONSTRAINED");
  const SparseMatrix k = ReducedStiffness(kt, dofs);
  if (const std::string missing = ShipMassMissing(model, dofs); !missing.empty()) {
    return fail(missing);
  }
  const SparseMatrix m = ReducedMass(model, mass, dofs, context.mass.kind, problem->rigid_bodies(),
                                     problem->surface_loads(), x);
  for (int c : dofs.free_components()) {
    if (!(m.coeff(dofs.equation(c), dofs.equation(c)) > 0.0)) {
      return fail(ComponentName(c) + " IS FREE BUT HAS NO MASS");
    }
  }
  const bool diagonal_mass = context.mass.kind == solve::MassMatrixKind::kLumpedDiagonal &&
                             problem->rigid_bodies().empty();

  // How many modes, which solver.
  const int print_request = sub.mode.print_count;
  const int nev = ModeCount(context, n, print_request);
  const bool dense = UseDense(context, n, nev);
  result.dense = dense;
  Eigenpairs pairs = dense ? SolveDense(k, m, diagonal_mass, nev) : SolveSparse(k, m, nev, context);
  if (!pairs.error.empty()) return fail("EIGENSOLUTION FAILED: " + pairs.error);
  const int found = static_cast<int>(pairs.values.size());

  double worst = 0.0;
  ListModes(ModesOf(k, m, pairs, dofs.free_components(), model.node_count(), &worst), label,
            &result);
  result.print_count = print_request == 0 ? found : std::min(print_request, found);
  result.summary.status = solve::SolveStatus::kConverged;
  result.summary.iterations = pairs.iterations;
  result.summary.residual = worst;
  return result;
}

std::string FormatModeReport(const model::Model& model, const ModeResult& result) {
  std::string s;
  char buf[200];
  std::snprintf(buf, sizeof buf, "MODE: %d modes of %d free components (%s solver)\n",
                static_cast<int>(result.modes.size()), result.free_count,
                result.dense ? "dense" : "sparse shift-and-invert");
  s += buf;
  s += "  MODE   OMEGA (RAD/T)   FREQUENCY (1/T)      PERIOD (T)      MODAL MASS\n";
  for (const Mode& md : result.modes) {
    std::snprintf(buf, sizeof buf, "%6d %15.6g %17.6g %15.6g %15.6g\n", md.number, md.omega,
                  md.frequency, md.period, md.modal_mass);
    s += buf;
  }
  const int shown = std::min(result.print_count, static_cast<int>(result.modes.size()));
  for (int j = 0; j < shown; ++j) {
    const Mode& md = result.modes[static_cast<std::size_t>(j)];
    std::snprintf(buf, sizeof buf, "\nMODE SHAPE %d   OMEGA %.6g   PERIOD %.6g\n", md.number,
                  md.omega, md.period);
    s += buf;
    s += "  NODE            X            Y            Z\n";
    for (int i = 0; i < model.node_count(); ++i) {
      std::snprintf(buf, sizeof buf, "%6d %12.5g %12.5g %12.5g\n", model.nodes[i].id.number,
                    md.shape[3 * i], md.shape[3 * i + 1], md.shape[3 * i + 2]);
      s += buf;
    }
  }
  return s;
}

std::string FormatModeShapeFile(const model::Model& model, const ModeResult& result) {
  if (!result.write_file) return {};
  std::string s;
  char buf[200];
  const int shown = std::min(result.print_count, static_cast<int>(result.modes.size()));
  for (int j = 0; j < shown; ++j) {
    const Mode& md = result.modes[static_cast<std::size_t>(j)];
    std::snprintf(buf, sizeof buf, "MODE %d OMEGA %.17g FREQUENCY %.17g PERIOD %.17g\n", md.number,
                  md.omega, md.frequency, md.period);
    s += buf;
    for (int i = 0; i < model.node_count(); ++i) {
      std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g\n", model.nodes[i].id.number,
                    md.shape[3 * i], md.shape[3 * i + 1], md.shape[3 * i + 2]);
      s += buf;
    }
  }
  return s;
}

}  // namespace seadyn::analysis
