#include "seadyn/model/model.h"

#include <algorithm>

#include "seadyn/model/state.h"

namespace seadyn::model {

Eigen::Vector3d Gravity::direction() const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  if (axis >= 0) d[axis] = sign;
  return d;
}

namespace {

// Index of the entry with `number` in a vector sorted by number, or -1.
template <typename T>
int FindByNumber(const std::vector<T>& table, int number) {
  const auto it = std::lower_bound(table.begin(), table.end(), number,
                                   [](const T& entry, int n) { return entry.number < n; });
  if (it == table.end() || it->number != number) return -1;
  return static_cast<int>(it - table.begin());
}

}  // namespace

int Model::FindMaterial(int number) const { return FindByNumber(materials, number); }
int Model::FindBody(int number) const { return FindByNumber(bodies, number); }
int Model::FindLimit(int number) const { return FindByNumber(limits, number); }
int Model::FindFlow(int number) const { return FindByNumber(flows, number); }
int Model::FindTimeFunction(int number) const { return FindByNumber(time_functions, number); }

physics::ShipParticulars Ship::particulars() const {
  physics::ShipParticulars p;
  p.length = length;
  p.end_wind_area = end_wind_area;
  p.side_wind_area = side_wind_area;
  p.waterline_length = waterline_length;
  p.beam = beam;
  p.draft = draft;
  p.displacement = displacement;
  p.propeller_area = propeller_area;
  p.propeller_coefficient = propeller_coefficient;
  p.resistance_coefficient = resistance_coefficient;
  p.wetted_surface_coefficient = wetted_surface_coefficient;
  p.midship_coefficient = midship_coefficient;
  p.water_depth = water_depth;
  return p;
}

int Model::FindShip(NodeId node) const {
  for (std::size_t i = 0; i < ships.size(); ++i) {
    if (ships[i].node == node) return static_cast<int>(i);
  }
  return -1;
}

int Model::FindRigidBody(NodeId node) const {
  const auto it =
      std::lower_bound(rigid_bodies.begin(), rigid_bodies.end(), node,
                       [](const RigidBody& body, NodeId n) { return body.position_node < n; });
  if (it == rigid_bodies.end() || it->position_node != node) return -1;
  return static_cast<int>(it - rigid_bodies.begin());
}

State MakeInitialState(const Model& model) {
  State state;
  const int nn = model.node_count();
  const int ne = model.element_count();
  state.time = 0.0;
  state.positions.resize(3 * nn);
  state.velocities = Eigen::VectorXd::Zero(3 * nn);
  state.fixity.resize(static_cast<std::size_t>(3 * nn));
  for (int i = 0; i < nn; ++i) {
    const Node& n = model.nodes[static_cast<std::size_t>(i)];
    state.positions.segment<3>(3 * i) = n.position;
    for (int c = 0; c < 3; ++c) {
      state.fixity[static_cast<std::size_t>(3 * i + c)] =
          n.constraints[static_cast<std::size_t>(c)];
    }
  }
  state.unstretched_lengths.resize(ne);
  state.tensions.resize(ne);
  state.active.assign(static_cast<std::size_t>(ne), true);
  for (int e = 0; e < ne; ++e) {
    const Element& el = model.elements[static_cast<std::size_t>(e)];
    state.active[static_cast<std::size_t>(e)] = el.initial_length > 0.0;
    state.unstretched_lengths[e] = el.unstretched_length;
    state.tensions[e] = el.initial_tension;
  }
  return state;
}

}  // namespace seadyn::model
