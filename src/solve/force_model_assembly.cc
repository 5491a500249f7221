// The force model's element data, the tangent's sparsity pattern, the nodal residual and the
// tangent stiffness.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/model/environment.h"
#include "seadyn/physics/line_element.h"
#include "seadyn/solve/force_model.h"

namespace seadyn::solve {

namespace {

/// A tension-only element this close to its unstretched length (relative strain) keeps the
/// axial stiffness of its law in the tangent (section 2: the stiffness is zero only when the
/// element is shortened beyond its unstretched length). ISIGO 1 starts exactly there.
constexpr double kUnstretchedWindow = 1e-9;
/// The strain at which that axial stiffness is taken (the loading side of ε = 0).
constexpr double kLoadingStrain = 1e-9;

}  // namespace

/// One element's end forces, stiffness and state at x.
struct ForceModel::ElementResult {
  Eigen::Vector3d f1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d f2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double tension = 0.0;
  double length = 0.0;
  double strain = 0.0;
  bool straight = true;
  bool slack = false;
  bool degenerate = false;
};

// ---------------------------------------------------------------------------------------------
// Element data, pattern and scratch

void ForceModel::SetupElements(const model::State& start) {
  const model::Model& m = *model_;
  const int ne = m.element_count();
  elements_.resize(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    const model::Material& mat = m.materials[static_cast<std::size_t>(el.material_index)];
    ElementData& d = elements_[static_cast<std::size_t>(e)];
    d.a = el.nodes[0].index();
    d.b = el.nodes[1].index();
    d.active = start.active[static_cast<std::size_t>(e)];
    d.l0 = start.unstretched_lengths[e];
    d.law = &mat.law;
    d.kind = el.kind;
    d.compression = el.kind == model::ElementKind::kCompression
                        ? physics::Compression::kSupported
                        : physics::Compression::kTensionOnly;
    d.fluid = model::FluidOf(m, el.fluid_index);
    d.diameter = mat.diameter;
    d.drag_code = mat.drag_code;
    if (el.kind == model::ElementKind::kCatenary) {
      d.weight = model::LineWeightPerLength(m, mat, el.fluid_index);
    }
    // Dummy tension: the start state's tension (ISIGO 1: SIG/TENS; the previous SAO's
    // tensions after the first), and never below the model's ISIGO 1/2 dummy tension SIG/TENS
    // (ISIGO 2 computes the start tension from DSO, so SIG is kept in the model).
    d.dummy_tension = std::max(start.tensions[e], el.dummy_tension);
  }
}

void ForceModel::SetupAssembly() {
  // The sparsity pattern and the scratch of the residual and the tangent.
  const int nn = model_->node_count();
  const int ne = element_count();
  const int nc = component_count();
  BuildPattern();
  assembly_.element_tension.assign(static_cast<std::size_t>(ne), 0.0);
  assembly_.node_force_scale = Eigen::VectorXd::Zero(nn);
  assembly_.damping_scratch = Eigen::VectorXd::Zero(nc);
  damping_.diagonal = Eigen::VectorXd::Zero(nc);
  damping_.node = Eigen::VectorXd::Zero(nc);
  // Only where drag can act (a FLUI record): the residual needs no such entries otherwise.
  if (!model_->fluids.empty())
    damping_.elements.assign(static_cast<std::size_t>(ne), ElementDrag{});
  loads_.scale = 0.0;
  for (int c = 0; c < nc; ++c) loads_.scale = std::max(loads_.scale, std::abs(loads_.gravity[c]));
  for (const PointLoad& l : loads_.points) loads_.scale = std::max(loads_.scale, std::abs(l.value));
}

void ForceModel::BuildPattern() {
  // The lower triangle in 3x3 node blocks, built column by column in linear time: node n's
  // neighbours m > n (through any element) in increasing order; column 3n + j holds rows
  // 3n + j .. 3n + 2 of its own block, then the three rows of each neighbour.
  const int nn = model_->node_count();
  const int nc = component_count();
  // The node pairs coupled: each element's ends and, for an end on a rigid body, its body's
  // pair in its place (every two of the nodes the element's kinematics involves), and each
  // body's own pair.
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(elements_.size());
  for (const ElementData& d : elements_) {
    if (d.a != d.b) pairs.emplace_back(std::min(d.a, d.b), std::max(d.a, d.b));
    if (rigid_.empty() || (rigid_.slave_index(d.a) < 0 && rigid_.slave_index(d.b) < 0)) continue;
    std::vector<int> nodes;
    for (const int n : {d.a, d.b}) {
      const int s = rigid_.slave_index(n);
      if (s < 0) {
        nodes.push_back(n);
        continue;
      }
      const RigidBodies::Body& b = rigid_.bodies()[static_cast<std::size_t>(
          rigid_.slaves()[static_cast<std::size_t>(s)].body)];
      nodes.push_back(b.position);
      nodes.push_back(b.angle);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        if (nodes[i] < nodes[j]) pairs.emplace_back(nodes[i], nodes[j]);
      }
    }
  }
  for (const RigidBodies::Body& b : rigid_.bodies()) pairs.emplace_back(b.position, b.angle);
  std::vector<int> start(static_cast<std::size_t>(nn) + 1, 0);
  for (const auto& [lo, hi] : pairs) ++start[static_cast<std::size_t>(lo) + 1];
  for (int n = 0; n < nn; ++n) start[n + 1] += start[n];
  std::vector<int> neighbours(static_cast<std::size_t>(start[nn]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& [lo, hi] : pairs) neighbours[static_cast<std::size_t>(fill[lo]++)] = hi;
  }
  // Sort and deduplicate each node's list in place (parallel elements share a block).
  std::vector<int> count(static_cast<std::size_t>(nn), 0);
  for (int n = 0; n < nn; ++n) {
    auto b = neighbours.begin() + start[n];
    auto e = neighbours.begin() + start[n + 1];
    std::sort(b, e);
    count[n] = static_cast<int>(std::unique(b, e) - b);
  }
  std::vector<int> outer(static_cast<std::size_t>(nc) + 1, 0);
  for (int n = 0; n < nn; ++n) {
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * n + j;
      outer[c + 1] = outer[c] + (3 - j) + 3 * count[n];
    }
  }
  assembly_.pattern = std::make_unique<SparseMatrix>(nc, nc);
  assembly_.pattern->resizeNonZeros(outer[nc]);
  std::copy(outer.begin(), outer.end(), assembly_.pattern->outerIndexPtr());
  int* inner = assembly_.pattern->innerIndexPtr();
  for (int n = 0; n < nn; ++n) {
    for (int j = 0; j < 3; ++j) {
      int q = outer[3 * n + j];
      for (int i = j; i < 3; ++i) inner[q++] = 3 * n + i;
      for (int k = 0; k < count[n]; ++k) {
        const int m = neighbours[static_cast<std::size_t>(start[n] + k)];
        for (int i = 0; i < 3; ++i) inner[q++] = 3 * m + i;
      }
    }
  }
  std::fill(assembly_.pattern->valuePtr(), assembly_.pattern->valuePtr() + outer[nc], 0.0);
  // Slots: (3n + i, 3n + j), i >= j, is outer[3n + j] + i - j; (3m + i, 3n + j) for the k-th
  // neighbour m of n is outer[3n + j] + (3 - j) + 3k + i.
  auto block = [&](int n, int i, int j) { return outer[3 * n + j] + i - j; };
  assembly_.diagonal_slot.resize(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) assembly_.diagonal_slot[static_cast<std::size_t>(c)] = outer[c];
  assembly_.element_slots.resize(elements_.size());
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const ElementData& d = elements_[e];
    ElementSlots& sl = assembly_.element_slots[e];
    int q = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j, ++q) {
        sl.da[static_cast<std::size_t>(q)] = block(d.a, i, j);
        sl.db[static_cast<std::size_t>(q)] = block(d.b, i, j);
      }
    }
    if (d.a == d.b) continue;
    const int lo = std::min(d.a, d.b);
    const int hi = std::max(d.a, d.b);
    const auto b = neighbours.begin() + start[lo];
    const int k = static_cast<int>(std::lower_bound(b, b + count[lo], hi) - b);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        sl.off[static_cast<std::size_t>(3 * i + j)] = outer[3 * lo + j] + (3 - j) + 3 * k + i;
      }
    }
  }
}

void ForceModel::ScatterElementBlock(int e, const Eigen::Matrix3d& block, double off_sign,
                                     double* v) const {
  const ElementData& d = elements_[static_cast<std::size_t>(e)];
  const ElementSlots& s = assembly_.element_slots[static_cast<std::size_t>(e)];
  const DofMap& dofs = constraints_.dofs;
  const int a3 = 3 * d.a;
  const int b3 = 3 * d.b;
  // The ends' free components, read once (this runs for every element at every tangent).
  const bool fa[3] = {dofs.is_free(a3), dofs.is_free(a3 + 1), dofs.is_free(a3 + 2)};
  const bool fb[3] = {dofs.is_free(b3), dofs.is_free(b3 + 1), dofs.is_free(b3 + 2)};
  int q = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j, ++q) {
      if (fa[i] && fa[j]) v[s.da[static_cast<std::size_t>(q)]] += block(i, j);
      if (fb[i] && fb[j]) v[s.db[static_cast<std::size_t>(q)]] += block(i, j);
    }
  }
  if (d.a == d.b) return;
  const bool* f_hi = d.a > d.b ? fa : fb;
  const bool* f_lo = d.a > d.b ? fb : fa;
  for (int i = 0; i < 3; ++i) {
    if (!f_hi[i]) continue;
    for (int j = 0; j < 3; ++j) {
      // Entry (hi i, lo j) of the off-diagonal node block off_sign·block (block symmetric).
      if (f_lo[j]) v[s.off[static_cast<std::size_t>(3 * i + j)]] += off_sign * block(i, j);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Residual and tangent

bool ForceModel::EvaluateElement(int e, const Eigen::VectorXd& x, ElementResult* out,
                                 std::string* why, bool stiffness) {
  ElementData& d = elements_[static_cast<std::size_t>(e)];
  const Eigen::Vector3d x1 = x.segment<3>(3 * d.a);
  const Eigen::Vector3d x2 = x.segment<3>(3 * d.b);
  if (d.kind == model::ElementKind::kCatenary) {
    physics::CatenaryOptions opt;
    opt.start_horizontal_tension = d.catenary_h;
    opt.start_vertical_tension = d.catenary_v;
    const physics::CatenaryResponse c =
        physics::CatenaryElement(x1, x2, d.l0, d.weight, *d.law, model_->flags.gravity.up(), opt);
    if (c.status != physics::CatenaryStatus::kSolved) {
      if (why != nullptr) *why = physics::CatenaryMessage(c.status, e + 1);
      return false;
    }
    d.catenary_h = c.horizontal_tension;
    d.catenary_v = c.top_vertical_tension;
    out->f1 = c.line.f1;
    out->f2 = c.line.f2;
    out->k = c.line.k;
    out->tension = c.top_tension;
    out->length = c.line.length;
    out->direction = c.line.direction;
    out->straight = false;
    out->slack = c.line.slack;
    out->strain = c.line.strain;
    return true;
  }
  const physics::LineResponse s =
      physics::StraightElement(x1, x2, d.l0, *d.law, d.compression, stiffness);
  out->f1 = s.f1;
  out->f2 = s.f2;
  if (stiffness) out->k = s.k;  // (left as it was without: nothing reads it then)
  out->tension = s.tension;
  out->length = s.length;
  out->direction = s.direction;
  out->straight = true;
  out->slack = s.slack;
  out->strain = s.strain;
  out->degenerate = s.degenerate;
  return true;
}

bool ForceModel::Residual(double load_factor, const Eigen::VectorXd& x, Eigen::VectorXd* r,
                          std::string* why) {
  return Residual(FactorsAt(load_factor), x, r, why);
}

bool ForceModel::Residual(const LoadFactors& f, const Eigen::VectorXd& x_in, Eigen::VectorXd* r,
                          std::string* why) {
  const Eigen::VectorXd& x = Kinematic(x_in);  // the slaves where their bodies put them
  const int nc = component_count();
  if (r->size() != nc) r->resize(nc);
  *r = f.gravity * loads_.gravity;
  for (const PointLoad& l : loads_.points) {
    (*r)[l.component] += f.sets[static_cast<std::size_t>(l.set)] * l.value;
  }
  damping_.diagonal.setZero();
  damping_.node.setZero();
  for (ElementDrag& d : damping_.elements) d.valid = false;
  if (!surface_.empty()) MarkSurfaceNodes();
  // DYN (SetKinematics velocities): drag from the node velocities also in still water.
  const bool flow =
      (flow_.index >= 0 || flow_.override_field || kinematics_.moving) && !model_->fluids.empty();
  if (flow && f.fluid != 0.0) {
    if (!AddDrag(f.fluid, f.flow, x, r, why)) {
      r->setZero();
      return false;
    }
  }
  if (!seabed_.contacts.empty()) AddSeabed(x, r);
  if (!surface_.empty() && !AddSurfaceLoads(f, x, r, why)) {
    r->setZero();
    return false;
  }
  damping_.diagonal += damping_.node;  // the bodies' and the seabed's diagonal
  if (!AddElementForces(x, r, why)) {
    r->setZero();
    return false;
  }
  FoldSlaves(r);
  if (!r->allFinite()) {
    if (why != nullptr) {
      int c = 0;
      while (c < nc && std::isfinite((*r)[c])) ++c;
      *why = "the nodal residual is not a finite number at " + ComponentName(c);
    }
    r->setZero();
    return false;
  }
  return true;
}

bool ForceModel::AddElementForces(const Eigen::VectorXd& x, Eigen::VectorXd* r, std::string* why) {
  // The element end forces, their tensions and the force scale at each node.
  assembly_.node_force_scale.setZero();
  ElementResult er;
  for (int e = 0; e < element_count(); ++e) {
    const ElementData& d = elements_[static_cast<std::size_t>(e)];
    if (!d.active) {
      assembly_.element_tension[static_cast<std::size_t>(e)] = 0.0;
      continue;
    }
    if (!EvaluateElement(e, x, &er, why, /*stiffness=*/false)) return false;
    r->segment<3>(3 * d.a) += er.f1;
    r->segment<3>(3 * d.b) += er.f2;
    // A straight element's end forces are ±T n: |f| = |T| without a square root.
    const bool along = er.straight && !er.degenerate;
    const double f1 = along ? std::abs(er.tension) : er.f1.norm();
    const double f2 = along ? f1 : er.f2.norm();
    assembly_.node_force_scale[d.a] += f1;
    assembly_.node_force_scale[d.b] += f2;
    assembly_.element_tension[static_cast<std::size_t>(e)] = er.tension;
  }
  return true;
}

SparseMatrix ForceModel::MakeTangentMatrix() const { return *assembly_.pattern; }

bool ForceModel::Tangent(double load_factor, const Eigen::VectorXd& x_in,
                         const TangentOptions& options, SparseMatrix* k, std::string* why) {
  const Eigen::VectorXd& x = Kinematic(x_in);
  double* v = k->valuePtr();
  const int nnz = static_cast<int>(k->nonZeros());
  std::fill(v, v + nnz, 0.0);
  if (!AddRigidCurvature(load_factor, x, v, why)) return false;
  if (!AddElementStiffness(x, options, v, why)) return false;
  if (!surface_.empty()) AddSurfaceStiffness(x, v);
  if (!seabed_.contacts.empty()) AddSeabedStiffness(x, v);
  if (options.damping > 0.0) AddNumericalDamping(options.damping, v);
  const std::vector<bool>& free = constraints_.free;
  const int nc = component_count();
  for (int c = 0; c < nc; ++c) {
    if (!free[static_cast<std::size_t>(c)]) {
      v[assembly_.diagonal_slot[static_cast<std::size_t>(c)]] = 1.0;
    }
  }
  for (int i = 0; i < nnz; ++i) {
    if (!std::isfinite(v[i])) {
      if (why != nullptr) *why = "the tangent stiffness matrix is not finite";
      return false;
    }
  }
  return true;
}

bool ForceModel::AddElementStiffness(const Eigen::VectorXd& x, const TangentOptions& options,
                                     double* v, std::string* why) {
  // Each active element's block, and the diagonal terms that numerical damping scales.
  Eigen::VectorXd& diagonal = assembly_.damping_scratch;
  diagonal.setZero();
  ElementResult er;
  Eigen::Matrix3d ke;
  for (int e = 0; e < element_count(); ++e) {
    const ElementData& d = elements_[static_cast<std::size_t>(e)];
    if (!d.active) continue;
    if (!EvaluateElement(e, x, &er, why)) return false;
    ke = er.k;
    if (er.straight && !er.degenerate) {
      const Eigen::Vector3d& n = er.direction;
      if (er.slack && d.compression == physics::Compression::kTensionOnly &&
          er.strain >= -kUnstretchedWindow) {
        const double axial = d.law->Stiffness(kLoadingStrain) / d.l0;
        if (std::isfinite(axial)) ke.noalias() += axial * (n * n.transpose());
      }
      if (options.dummy_tensions) {
        const double dummy = d.dummy_tension;
        const double t = std::max(er.tension, 0.0);
        if (dummy > t && er.length > 0.0) {
          ke += ((dummy - t) / er.length) * (Eigen::Matrix3d::Identity() - n * n.transpose());
        }
      }
    }
    if (!rigid_.empty() && (rigid_.slave_index(d.a) >= 0 || rigid_.slave_index(d.b) >= 0)) {
      // An end on a rigid body: the blocks of its pair (and their diagonals for DMU).
      ScatterRigidElement(e, ke, v, &diagonal);
      continue;
    }
    for (int q = 0; q < 3; ++q) {
      diagonal[3 * d.a + q] += ke(q, q);
      diagonal[3 * d.b + q] += ke(q, q);
    }
    // K_e's off-diagonal block is −k (k symmetric).
    ScatterElementBlock(e, ke, -1.0, v);
  }
  return true;
}

void ForceModel::AddNumericalDamping(double damping, double* v) const {
  // DMU times the largest of each node's three element diagonal terms, on its free components.
  const Eigen::VectorXd& diagonal = assembly_.damping_scratch;
  const std::vector<bool>& free = constraints_.free;
  for (int n = 0; n < model_->node_count(); ++n) {
    const double dn =
        damping * std::max({diagonal[3 * n], diagonal[3 * n + 1], diagonal[3 * n + 2], 0.0});
    for (int j = 0; j < 3; ++j) {
      const int c = 3 * n + j;
      if (free[static_cast<std::size_t>(c)]) {
        v[assembly_.diagonal_slot[static_cast<std::size_t>(c)]] += dn;
      }
    }
  }
}

void ForceModel::Tensions(const Eigen::VectorXd& x_in, Eigen::VectorXd* t) {
  const Eigen::VectorXd& x = Kinematic(x_in);
  if (t->size() != element_count()) t->resize(element_count());
  ElementResult er;
  for (int e = 0; e < element_count(); ++e) {
    (*t)[e] = 0.0;
    if (!elements_[static_cast<std::size_t>(e)].active) continue;
    if (EvaluateElement(e, x, &er, nullptr, false) && std::isfinite(er.tension)) {
      (*t)[e] = er.tension;
    }
  }
}

double ForceModel::MaxTension(const Eigen::VectorXd& x_in) {
  const Eigen::VectorXd& x = Kinematic(x_in);
  ElementResult er;
  double t = 0.0;
  for (int e = 0; e < element_count(); ++e) {
    if (!elements_[static_cast<std::size_t>(e)].active) continue;
    if (EvaluateElement(e, x, &er, nullptr, false) && std::isfinite(er.tension)) {
      t = std::max(t, er.tension);
    }
  }
  return t;
}

}  // namespace seadyn::solve
