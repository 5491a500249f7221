// Nodal mass with added mass (see mass.h for the readings).

#include "seadyn/solve/mass.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "seadyn/model/environment.h"
#include "seadyn/physics/drag.h"

namespace seadyn::solve {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

bool SizesMatch(const model::Model& model, const model::State& state) {
  const int nn = model.node_count();
  const int ne = model.element_count();
  return state.positions.size() == 3 * nn && state.unstretched_lengths.size() == ne &&
         static_cast<int>(state.active.size()) == ne;
}

// The projector normal to the element's direction at the state's positions; the identity for
// a zero-length element (direction undefined: isotropic added mass).
Eigen::Matrix3d NormalProjector(const model::Model& model, const model::State& state, int e) {
  const model::Element& el = model.elements[static_cast<std::size_t>(e)];
  const Eigen::Vector3d d = state.positions.segment<3>(3 * el.nodes[1].index()) -
                            state.positions.segment<3>(3 * el.nodes[0].index());
  const double len = d.norm();
  if (!(len > 0.0)) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d t = d / len;
  return Eigen::Matrix3d::Identity() - t * t.transpose();
}

// Fills every value of `mass` (sizes already right). No allocation.
void Fill(const model::Model& model, const model::State& state, const MassOptions& options,
          NodalMass* mass) {
  const int nn = model.node_count();
  const int ne = model.element_count();
  const bool directional = options.kind != MassMatrixKind::kLumpedDiagonal;
  const bool consistent = options.kind == MassMatrixKind::kConsistent;
  for (int i = 0; i < nn; ++i) mass->blocks[static_cast<std::size_t>(i)].setZero();
  mass->structural.setZero();
  mass->added.setZero();
  if (consistent) {
    std::fill(mass->consistent.valuePtr(),
              mass->consistent.valuePtr() + mass->consistent.nonZeros(), 0.0);
  }

  for (int e = 0; e < ne; ++e) {
    if (!state.active[static_cast<std::size_t>(e)]) continue;
    const model::Element& el = model.elements[static_cast<std::size_t>(e)];
    const int a = el.nodes[0].index();
    const int b = el.nodes[1].index();
    const double ms = ElementStructuralMass(model, state, e);
    const double ma = options.added_mass ? ElementAddedMass(model, state, e) : 0.0;
    const Eigen::Matrix3d p =
        directional && ma != 0.0 ? NormalProjector(model, state, e) : Eigen::Matrix3d::Identity();
    // The element's total mass tensor; each end gets half (lumped, or the row sums of the
    // consistent matrix: (2 + 1)/6 = 1/2).
    const Eigen::Matrix3d m = ms * Eigen::Matrix3d::Identity() + ma * p;
    mass->blocks[static_cast<std::size_t>(a)] += 0.5 * m;
    mass->blocks[static_cast<std::size_t>(b)] += 0.5 * m;
    mass->structural[a] += 0.5 * ms;
    mass->structural[b] += 0.5 * ms;
    mass->added[a] += 0.5 * ma;
    mass->added[b] += 0.5 * ma;
    if (consistent) {
      // (l0/6) [[2M, M], [M, 2M]] with M the mass per length tensor: m/6 and m/3 blocks.
      SparseMatrix& k = mass->consistent;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          const double v = m(r, c);
          if (v == 0.0) continue;
          k.coeffRef(3 * a + r, 3 * a + c) += v / 3.0;
          k.coeffRef(3 * b + r, 3 * b + c) += v / 3.0;
          k.coeffRef(3 * a + r, 3 * b + c) += v / 6.0;
          k.coeffRef(3 * b + r, 3 * a + c) += v / 6.0;
        }
      }
    }
  }

  for (const model::BodyLocation& bl : model.body_locations) {
    const model::Body& body = model.bodies[static_cast<std::size_t>(bl.body_index)];
    const int i = bl.node.index();
    const double ms = model::BodyMass(model, body);
    double ma = 0.0;
    if (options.added_mass) {
      const Eigen::Vector3d x = state.positions.segment<3>(3 * i);
      ma = model::BodyAddedMass(model, body, model::FluidIndexAt(model, x));
    }
    Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
    if (directional && body.cylinder() && ma != 0.0) {
      // O(NE) lookup, no allocation: the cylinder's orienting elements (6.4 note 1).
      const Eigen::Vector3d axis =
          model::CylinderAxis(model, state.positions, model::CylinderAxisElements(model, bl.node));
      if (axis.squaredNorm() > 0.0) p -= axis * axis.transpose();
    }
    const Eigen::Matrix3d m = ms * Eigen::Matrix3d::Identity() + ma * p;
    mass->blocks[static_cast<std::size_t>(i)] += m;
    mass->structural[i] += ms;
    mass->added[i] += ma;
    if (consistent) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          if (m(r, c) != 0.0) mass->consistent.coeffRef(3 * i + r, 3 * i + c) += m(r, c);
        }
      }
    }
  }

  for (int i = 0; i < nn; ++i) {
    mass->diagonal.segment<3>(3 * i) = mass->blocks[static_cast<std::size_t>(i)].diagonal();
  }
}

}  // namespace

bool MassOptions::IsValid(std::string* /*why*/) const { return true; }

double ElementStructuralMass(const model::Model& model, const model::State& state, int e) {
  if (!state.active[static_cast<std::size_t>(e)]) return 0.0;
  const model::Element& el = model.elements[static_cast<std::size_t>(e)];
  return model::LineMassPerLength(model, model.material_of(el)) * state.unstretched_lengths[e];
}

double ElementAddedMass(const model::Model& model, const model::State& state, int e) {
  if (!state.active[static_cast<std::size_t>(e)]) return 0.0;
  const model::Element& el = model.elements[static_cast<std::size_t>(e)];
  return model::LineAddedMassPerLength(model, model.material_of(el), el.fluid_index) *
         state.unstretched_lengths[e];
}

NodalMass ComputeNodalMass(const model::Model& model, const model::State& state,
                           const MassOptions& options) {
  NodalMass mass;
  mass.kind = options.kind;
  if (!SizesMatch(model, state)) return mass;
  const int nn = model.node_count();
  mass.blocks.assign(static_cast<std::size_t>(nn), Eigen::Matrix3d::Zero());
  mass.diagonal = Eigen::VectorXd::Zero(3 * nn);
  mass.structural = Eigen::VectorXd::Zero(nn);
  mass.added = Eigen::VectorXd::Zero(nn);
  if (options.kind == MassMatrixKind::kConsistent) {
    // Pattern: every node's full 3x3 block and both off-diagonal blocks of every element
    // (active or not, so that activation does not change the pattern).
    std::vector<Eigen::Triplet<double, int>> t;
    t.reserve(static_cast<std::size_t>(9 * nn + 18 * model.element_count()));
    for (int i = 0; i < nn; ++i) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) t.emplace_back(3 * i + r, 3 * i + c, 0.0);
      }
    }
    for (const model::Element& el : model.elements) {
      const int a = el.nodes[0].index();
      const int b = el.nodes[1].index();
      if (a == b) continue;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          t.emplace_back(3 * a + r, 3 * b + c, 0.0);
          t.emplace_back(3 * b + r, 3 * a + c, 0.0);
        }
      }
    }
    mass.consistent.resize(3 * nn, 3 * nn);
    mass.consistent.setFromTriplets(t.begin(), t.end());
    mass.consistent.makeCompressed();
  }
  Fill(model, state, options, &mass);
  return mass;
}

bool Update(const model::Model& model, const model::State& state, const MassOptions& options,
            NodalMass* mass) {
  if (mass == nullptr || !SizesMatch(model, state) || mass->kind != options.kind ||
      mass->node_count() != model.node_count() || mass->diagonal.size() != 3 * model.node_count()) {
    return false;
  }
  if (options.kind == MassMatrixKind::kConsistent &&
      mass->consistent.rows() != 3 * model.node_count()) {
    return false;
  }
  Fill(model, state, options, mass);
  return true;
}

}  // namespace seadyn::solve
