#include "seadyn/ros/outputs.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "seadyn/ros/msg_conversion.h"

namespace seadyn::rosnode {
namespace {

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

double ElementStrain(const model::Model& m, const model::State& s, int e) {
  const model::Element& el = m.elements[static_cast<std::size_t>(e)];
  const double l0 = s.unstretched_lengths[e];
  if (!(l0 > 0.0)) return 0.0;
  const double l = (s.position(el.nodes[1]) - s.position(el.nodes[0])).norm();
  return (l - l0) / l0;
}

bool BuildCableState(const model::Model& m, const model::State& s, const FrameMap& frames,
                     const std::string& world_frame, const std::vector<double>& paid_out,
                     const std::vector<double>& rates, const SolverStatus& status,
                     seadyn::CableState* out) {
  if (!s.positions.allFinite() || !s.velocities.allFinite() || !s.tensions.allFinite() ||
      !s.unstretched_lengths.allFinite() || !Finite(s.time) || !Finite(status.residual)) {
    return false;
  }
  for (double v : paid_out) {
    if (!Finite(v)) return false;
  }
  for (double v : rates) {
    if (!Finite(v)) return false;
  }
  const int nn = m.node_count();
  const int ne = m.element_count();
  out->header.frame_id = world_frame;
  out->node_ids.resize(nn);
  out->positions.resize(nn);
  out->velocities.resize(nn);
  for (int i = 0; i < nn; ++i) {
    const model::NodeId id = model::NodeId::FromIndex(i);
    out->node_ids[i] = id.number;
    out->positions[i] = ToPoint(frames.PointToWorld(s.position(id)));
    out->velocities[i] = ToVector(frames.LengthVectorToWorld(s.velocity(id)));
  }
  out->element_ids.resize(ne);
  out->element_nodes.resize(2 * ne);
  out->tensions.resize(ne);
  out->unstretched_lengths.resize(ne);
  out->strains.resize(ne);
  out->active.resize(ne);
  for (int e = 0; e < ne; ++e) {
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    out->element_ids[e] = el.id.number;
    out->element_nodes[2 * e] = el.nodes[0].number;
    out->element_nodes[2 * e + 1] = el.nodes[1].number;
    out->tensions[e] = frames.ForceToSi(s.tensions[e]);
    out->unstretched_lengths[e] = frames.LengthToSi(s.unstretched_lengths[e]);
    out->strains[e] = ElementStrain(m, s, e);
    out->active[e] = s.active[static_cast<std::size_t>(e)];
  }
  out->paid_out_lengths = paid_out;
  out->payout_rates = rates;
  out->sim_time = s.time;
  out->status = status.status;
  out->message = status.message;
  out->iterations = status.iterations;
  out->residual = status.residual;
  return true;
}

std_msgs::ColorRGBA TensionColour(double tension, double lo, double hi) {
  double u = hi > lo ? (tension - lo) / (hi - lo) : 0.0;
  if (!std::isfinite(u)) u = 0.0;
  u = std::clamp(u, 0.0, 1.0);
  std_msgs::ColorRGBA c;
  // Blue (0) → green (0.5) → red (1).
  c.r = static_cast<float>(std::clamp(2.0 * u - 1.0, 0.0, 1.0));
  c.g = static_cast<float>(1.0 - std::abs(2.0 * u - 1.0));
  c.b = static_cast<float>(std::clamp(1.0 - 2.0 * u, 0.0, 1.0));
  c.a = 1.0f;
  return c;
}

namespace {

/// BuildMarkers' seabed boxes (see outputs.h).
void AddSeabedMarkers(const model::Model& m, const model::State& s, const FrameMap& frames,
                      const std::string& world_frame, const MarkerOptions& options,
                      visualization_msgs::MarkerArray* out) {
  const model::Gravity& g = m.flags.gravity;
  if (!g.active() || m.node_count() == 0) return;
  // The cable's extent in the world (m), every node.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int i = 0; i < m.node_count(); ++i) {
    const Eigen::Vector3d w = frames.PointToWorld(s.positions.segment<3>(3 * i));
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  const double margin = std::max(5.0, 0.2 * std::max(hi.x() - lo.x(), hi.y() - lo.y()));
  for (std::size_t k = 0; k < m.limits.size(); ++k) {
    const model::LimitSet& ls = m.limits[k];
    if (ls.kind == model::LimitKind::kSurface) continue;
    bool used = false;
    for (const model::LimitLocation& l : m.limit_locations) {
      used = used || l.limit_index == static_cast<int>(k);
    }
    if (!used) continue;
    // The limit's height in the world: a deck point at the limit's vertical coordinate.
    Eigen::Vector3d deck = Eigen::Vector3d::Zero();
    deck[g.axis] = ls.coordinate;
    const double top = frames.PointToWorld(deck).z();  // REP 103: the deck's vertical is z
    visualization_msgs::Marker box;
    box.header.frame_id = world_frame;
    box.ns = options.ns + "_seabed";
    box.id = 2000 + static_cast<int>(k);
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    box.pose.orientation.w = 1.0;
    box.scale.x = hi.x() - lo.x() + 2.0 * margin;
    box.scale.y = hi.y() - lo.y() + 2.0 * margin;
    box.scale.z = 0.02;
    box.pose.position.x = 0.5 * (lo.x() + hi.x());
    box.pose.position.y = 0.5 * (lo.y() + hi.y());
    box.pose.position.z = top - 0.5 * box.scale.z;
    box.color.r = ls.elastic() ? 0.72f : 0.86f;
    box.color.g = ls.elastic() ? 0.62f : 0.76f;
    box.color.b = ls.elastic() ? 0.42f : 0.52f;
    box.color.a = 1.0f;
    out->markers.push_back(box);
  }
}

}  // namespace

bool BuildMarkers(const model::Model& m, const model::State& s, const FrameMap& frames,
                  const std::string& world_frame, const MarkerOptions& options,
                  bool topology_changed, visualization_msgs::MarkerArray* out) {
  if (!s.positions.allFinite() || !s.tensions.allFinite()) return false;
  out->markers.clear();
  if (topology_changed) {
    visualization_msgs::Marker del;
    del.header.frame_id = world_frame;
    del.ns = options.ns;
    del.action = visualization_msgs::Marker::DELETEALL;
    out->markers.push_back(del);
  }
  // Chains: consecutive active elements sharing a node (e's first node is e-1's second).
  visualization_msgs::Marker strip;
  int strip_id = 0;
  int last_node = 0;
  double last_tension = 0.0;
  auto flush = [&]() {
    if (strip.points.size() >= 2) out->markers.push_back(strip);
    strip.points.clear();
    strip.colors.clear();
  };
  auto start = [&]() {
    strip = visualization_msgs::Marker();
    strip.header.frame_id = world_frame;
    strip.ns = options.ns;
    strip.id = strip_id++;
    strip.type = visualization_msgs::Marker::LINE_STRIP;
    strip.action = visualization_msgs::Marker::ADD;
    strip.pose.orientation.w = 1.0;
    strip.scale.x = options.line_width;
    strip.color = TensionColour(0.0, 0.0, 1.0);
  };
  start();
  for (int e = 0; e < m.element_count(); ++e) {
    if (!s.active[static_cast<std::size_t>(e)]) continue;
    const model::Element& el = m.elements[static_cast<std::size_t>(e)];
    const double t = frames.ForceToSi(s.tensions[e]);
    if (strip.points.empty() || el.nodes[0].number != last_node) {
      flush();
      start();
      strip.points.push_back(ToPoint(frames.PointToWorld(s.position(el.nodes[0]))));
      strip.colors.push_back(TensionColour(t, options.tension_min, options.tension_max));
    } else {
      // The shared vertex: the mean of the two elements' tensions.
      strip.colors.back() =
          TensionColour(0.5 * (t + last_tension), options.tension_min, options.tension_max);
    }
    strip.points.push_back(ToPoint(frames.PointToWorld(s.position(el.nodes[1]))));
    strip.colors.push_back(TensionColour(t, options.tension_min, options.tension_max));
    last_node = el.nodes[1].number;
    last_tension = t;
  }
  flush();
  for (std::size_t i = 0; i < m.body_locations.size(); ++i) {
    const model::BodyLocation& bl = m.body_locations[i];
    const model::Body& b = m.bodies[static_cast<std::size_t>(bl.body_index)];
    visualization_msgs::Marker sphere;
    sphere.header.frame_id = world_frame;
    sphere.ns = options.ns;
    sphere.id = 1000 + static_cast<int>(i);
    sphere.type = visualization_msgs::Marker::SPHERE;
    sphere.action = visualization_msgs::Marker::ADD;
    sphere.pose.position = ToPoint(frames.PointToWorld(s.position(bl.node)));
    sphere.pose.orientation.w = 1.0;
    const double d =
        std::max(options.min_body_diameter, options.body_scale * frames.LengthToSi(b.diameter));
    sphere.scale.x = sphere.scale.y = sphere.scale.z = d;
    sphere.color.r = 1.0f;
    sphere.color.g = 0.6f;
    sphere.color.b = 0.1f;
    sphere.color.a = 1.0f;
    out->markers.push_back(sphere);
  }
  if (options.seabed) AddSeabedMarkers(m, s, frames, world_frame, options, out);
  return true;
}

bool BuildModeMarkers(const model::Model& m, const model::State& s, const FrameMap& frames,
                      const std::string& world_frame, const MarkerOptions& options,
                      const std::vector<ModeShapeToDraw>& modes, double amplitude,
                      visualization_msgs::MarkerArray* out) {
  if (!s.positions.allFinite() || !std::isfinite(amplitude)) return false;
  for (const ModeShapeToDraw& d : modes) {
    if (d.shape.size() != s.positions.size() || !d.shape.allFinite() ||
        !std::isfinite(d.frequency)) {
      return false;
    }
  }
  // A palette for the modes (repeats after eight).
  static constexpr float kPalette[8][3] = {
      {0.90f, 0.10f, 0.10f}, {0.10f, 0.60f, 0.95f}, {0.20f, 0.80f, 0.20f}, {0.95f, 0.60f, 0.05f},
      {0.70f, 0.20f, 0.90f}, {0.10f, 0.85f, 0.85f}, {0.95f, 0.30f, 0.70f}, {0.60f, 0.60f, 0.10f}};
  const auto paint = [](visualization_msgs::MarkerArray* a, float r, float g, float b) {
    for (visualization_msgs::Marker& mk : a->markers) {
      mk.color.r = r;
      mk.color.g = g;
      mk.color.b = b;
      mk.color.a = 1.0f;
      for (std_msgs::ColorRGBA& c : mk.colors) c = mk.color;
    }
  };
  visualization_msgs::MarkerArray result, part;
  visualization_msgs::Marker del;
  del.header.frame_id = world_frame;
  del.action = visualization_msgs::Marker::DELETEALL;
  result.markers.push_back(del);
  MarkerOptions o = options;
  o.seabed = false;  // the live markers draw it
  o.ns = "equilibrium";
  if (!BuildMarkers(m, s, frames, world_frame, o, false, &part)) return false;
  paint(&part, 0.6f, 0.6f, 0.6f);
  result.markers.insert(result.markers.end(), part.markers.begin(), part.markers.end());
  model::State displaced = s;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    displaced.positions = s.positions + amplitude * modes[k].shape;
    o.ns = "mode_" + std::to_string(k + 1);
    if (!BuildMarkers(m, displaced, frames, world_frame, o, false, &part)) return false;
    const float* c = kPalette[k % 8];
    paint(&part, c[0], c[1], c[2]);
    result.markers.insert(result.markers.end(), part.markers.begin(), part.markers.end());
    // The label at the node that moves most.
    int node = 0;
    double most = -1.0;
    for (int i = 0; i < m.node_count(); ++i) {
      const double d = modes[k].shape.segment<3>(3 * i).norm();
      if (d > most) {
        most = d;
        node = i;
      }
    }
    visualization_msgs::Marker text;
    text.header.frame_id = world_frame;
    text.ns = o.ns;
    text.id = 2000;
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.action = visualization_msgs::Marker::ADD;
    text.pose.position =
        ToPoint(frames.PointToWorld(displaced.position(model::NodeId::FromIndex(node))));
    text.pose.orientation.w = 1.0;
    text.scale.z = std::max(0.2, 4.0 * options.line_width);
    text.color.r = c[0];
    text.color.g = c[1];
    text.color.b = c[2];
    text.color.a = 1.0f;
    char label[64];
    std::snprintf(label, sizeof label, "mode %zu: %.4g Hz", k + 1, modes[k].frequency);
    text.text = label;
    result.markers.push_back(text);
  }
  *out = std::move(result);
  return true;
}

bool BuildPointCloud(const model::Model& m, const model::State& s, const FrameMap& frames,
                     const std::string& world_frame,
                     const std::function<double(const Eigen::Vector3d&)>& depth_of,
                     sensor_msgs::PointCloud2* out) {
  if (!s.positions.allFinite() || !s.tensions.allFinite()) return false;
  const int nn = m.node_count();
  std::vector<double> tension(static_cast<std::size_t>(nn), 0.0);
  std::vector<double> strain(static_cast<std::size_t>(nn), 0.0);
  std::vector<int> count(static_cast<std::size_t>(nn), 0);
  for (int e = 0; e < m.element_count(); ++e) {
    if (!s.active[static_cast<std::size_t>(e)]) continue;
    const double t = frames.ForceToSi(s.tensions[e]);
    const double eps = ElementStrain(m, s, e);
    for (model::NodeId n : m.elements[static_cast<std::size_t>(e)].nodes) {
      const auto i = static_cast<std::size_t>(n.index());
      tension[i] += t;
      strain[i] += eps;
      ++count[i];
    }
  }
  out->header.frame_id = world_frame;
  out->height = 1;
  out->is_dense = true;
  out->is_bigendian = false;
  sensor_msgs::PointCloud2Modifier mod(*out);
  mod.setPointCloud2Fields(
      6, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
      sensor_msgs::PointField::FLOAT32, "tension", 1, sensor_msgs::PointField::FLOAT32, "strain", 1,
      sensor_msgs::PointField::FLOAT32, "depth", 1, sensor_msgs::PointField::FLOAT32);
  mod.resize(static_cast<std::size_t>(nn));
  sensor_msgs::PointCloud2Iterator<float> x(*out, "x"), y(*out, "y"), z(*out, "z"),
      ten(*out, "tension"), str(*out, "strain"), dep(*out, "depth");
  for (int i = 0; i < nn; ++i, ++x, ++y, ++z, ++ten, ++str, ++dep) {
    const Eigen::Vector3d deck_p = s.position(model::NodeId::FromIndex(i));
    const Eigen::Vector3d p = frames.PointToWorld(deck_p);
    const auto k = static_cast<std::size_t>(i);
    const double c = count[k] > 0 ? count[k] : 1;
    double depth = depth_of ? frames.LengthToSi(depth_of(deck_p)) : 0.0;
    if (!std::isfinite(depth)) depth = 0.0;
    *x = static_cast<float>(p.x());
    *y = static_cast<float>(p.y());
    *z = static_cast<float>(p.z());
    *ten = static_cast<float>(tension[k] / c);
    *str = static_cast<float>(strain[k] / c);
    *dep = static_cast<float>(depth);
  }
  return true;
}

bool BuildWrench(const Eigen::Vector3d& force_world, const Eigen::Isometry3d& vehicle_to_world,
                 const Eigen::Vector3d& point_in_vehicle, const std::string& frame_id,
                 geometry_msgs::WrenchStamped* out) {
  if (!force_world.allFinite() || !vehicle_to_world.matrix().allFinite() ||
      !point_in_vehicle.allFinite()) {
    return false;
  }
  const Eigen::Vector3d f = vehicle_to_world.linear().transpose() * force_world;
  const Eigen::Vector3d torque = point_in_vehicle.cross(f);
  out->header.frame_id = frame_id;
  out->wrench.force = ToVector(f);
  out->wrench.torque = ToVector(torque);
  return true;
}

bool BuildWinch(const std::vector<double>& paid_out, const std::vector<double>& rates,
                const std::vector<double>& tensions, sensor_msgs::JointState* out) {
  const std::size_t n = paid_out.size();
  if (rates.size() != n || tensions.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!Finite(paid_out[i]) || !Finite(rates[i]) || !Finite(tensions[i])) return false;
  }
  out->name.resize(n);
  for (std::size_t i = 0; i < n; ++i) out->name[i] = "payout_" + std::to_string(i + 1);
  out->position = paid_out;
  out->velocity = rates;
  out->effort = tensions;
  return true;
}

geometry_msgs::TransformStamped PointTransform(const std::string& world_frame,
                                               const std::string& child,
                                               const Eigen::Vector3d& position) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = world_frame;
  t.child_frame_id = child;
  t.transform.translation = ToVector(position);
  t.transform.rotation.w = 1.0;
  return t;
}

void BuildNodeTransforms(const model::Model& m, const model::State& s, const FrameMap& frames,
                         const std::string& world_frame, const std::string& prefix, int every,
                         int free_end_node, std::vector<geometry_msgs::TransformStamped>* out) {
  if (every > 0) {
    for (int i = 0; i < m.node_count(); i += every) {
      const model::NodeId id = model::NodeId::FromIndex(i);
      out->push_back(PointTransform(world_frame, prefix + "node_" + std::to_string(id.number),
                                    frames.PointToWorld(s.position(id))));
    }
  }
  if (free_end_node > 0 && free_end_node <= m.node_count()) {
    out->push_back(PointTransform(world_frame, prefix + "free_end",
                                  frames.PointToWorld(s.position(model::NodeId{free_end_node}))));
  }
}

int FreeEndNode(const model::Model& m, const std::vector<int>& attached_nodes) {
  std::vector<int> degree(static_cast<std::size_t>(m.node_count()), 0);
  for (const model::Element& e : m.elements) {
    for (model::NodeId n : e.nodes) ++degree[static_cast<std::size_t>(n.index())];
  }
  int best = 0;
  for (int i = 0; i < m.node_count(); ++i) {
    const int number = i + 1;
    if (degree[static_cast<std::size_t>(i)] != 1) continue;
    const auto& c = m.nodes[static_cast<std::size_t>(i)].constraints;
    if (std::any_of(c.begin(), c.end(),
                    [](model::Constraint k) { return k != model::Constraint::kFree; })) {
      continue;  // a fixed end is not free
    }
    if (std::find(attached_nodes.begin(), attached_nodes.end(), number) != attached_nodes.end()) {
      continue;
    }
    best = number;
  }
  return best;
}

}  // namespace seadyn::rosnode
