#pragma once
/// \file
/// Building the node's output messages from a model and its state: CableState, the tension-
/// coloured MarkerArray, the PointCloud2 with tension/strain/depth fields, the attachment
/// WrenchStamped, the winch JointState and the tf transforms. Free functions, SI and world frame
/// (frames.h); tested without a master. Non-finite numbers never reach a message: a builder
/// given one returns false (the node then publishes nothing for that step and reports it).

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "seadyn/CableState.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/ros/frames.h"

namespace seadyn::rosnode {

/// The solver's word for CableState.
struct SolverStatus {
  uint8_t status = seadyn::CableState::STATUS_OK;
  std::string message;
  int iterations = 0;
  double residual = 0.0;
};

/// Engineering strain (l − l0)/l0 of element `e` at `state` (0 for l0 ≤ 0).
double ElementStrain(const model::Model& m, const model::State& s, int e);

/// Fills `out` (resized in place) from the state. `paid_out` and `rates` per payout end (m, m/s).
/// False (out untouched) when any number is not finite.
bool BuildCableState(const model::Model& m, const model::State& s, const FrameMap& frames,
                     const std::string& world_frame, const std::vector<double>& paid_out,
                     const std::vector<double>& rates, const SolverStatus& status,
                     seadyn::CableState* out);

/// Blue (low) → green → red (high) over [lo, hi] (N), clamped; alpha 1.
std_msgs::ColorRGBA TensionColour(double tension, double lo, double hi);

struct MarkerOptions {
  std::string ns = "seadyn";
  double tension_min = 0.0;        ///< N: colour range
  double tension_max = 5000.0;     ///< N
  double line_width = 0.05;        ///< m
  double body_scale = 1.0;         ///< multiplies the bodies' diameters (m)
  double min_body_diameter = 0.2;  ///< m: small bodies are drawn at least this big
  /// Draw each bottom limit set (LIMI JANCR 1 or 3, rigid or an elastic seabed) that has a
  /// node: a flat box at its height under the cable (namespace `ns` + "_seabed").
  bool seabed = true;
};

/// The cable as one LINE_STRIP per chain of elements (id 0.., per-vertex colours by tension:
/// each vertex the mean of the tensions of the strip's elements meeting there), inactive
/// elements left out, a SPHERE per body location (id 1000 + index), and with options.seabed a
/// CUBE per bottom limit set with a node (id 2000 + set index, namespace ns + "_seabed"): 2 cm
/// thick, its top at the limit's height, under the cable's horizontal extent with a margin of
/// 20 % of it (at least 5 m) on each side; sand-coloured (darker for an elastic seabed),
/// opaque (rviz's software rendering draws a translucent box black). `topology_changed`: the array
/// starts with a DELETEALL marker (so a strip that disappeared does not linger).
bool BuildMarkers(const model::Model& m, const model::State& s, const FrameMap& frames,
                  const std::string& world_frame, const MarkerOptions& options,
                  bool topology_changed, visualization_msgs::MarkerArray* out);

/// One mode shape to draw (BuildModeMarkers).
struct ModeShapeToDraw {
  Eigen::VectorXd shape;   ///< 3NN, deck axes (analysis::Mode::shape: largest |component| 1)
  double frequency = 0.0;  ///< Hz (the label)
};

/// The mode shapes for rviz (run_mode's latched ~mode_shapes): a DELETEALL first, then the
/// state's cable in grey (namespace "equilibrium"), then per mode k (1-based) namespace
/// "mode_k": the cable displaced by `amplitude` (deck length units) × the shape, one LINE_STRIP
/// per element chain and a sphere per body as BuildMarkers draws them, in one colour per mode,
/// and a TEXT_VIEW_FACING label "mode k: f Hz" (id 2000) at the node that moves most. False
/// (out untouched) when a number is not finite or a shape does not fit the model.
bool BuildModeMarkers(const model::Model& m, const model::State& s, const FrameMap& frames,
                      const std::string& world_frame, const MarkerOptions& options,
                      const std::vector<ModeShapeToDraw>& modes, double amplitude,
                      visualization_msgs::MarkerArray* out);

/// One point per node: float32 fields x, y, z (m), tension (N: the mean of the active elements
/// at the node), strain (their mean) and depth (m below the water surface, `depth_of` in deck
/// length units of a deck point, converted).
bool BuildPointCloud(const model::Model& m, const model::State& s, const FrameMap& frames,
                     const std::string& world_frame,
                     const std::function<double(const Eigen::Vector3d&)>& depth_of,
                     sensor_msgs::PointCloud2* out);

/// The wrench on the vehicle in the attachment's frame `frame_id`: `force_world` (N) the force
/// the cable exerts at the attachment point, `vehicle_to_world` the vehicle frame's pose,
/// `point_in_vehicle` the attachment point in that frame (m): force = Rᵀ f, torque = r × Rᵀ f
/// (the moment about the frame's origin; zero without an offset).
bool BuildWrench(const Eigen::Vector3d& force_world, const Eigen::Isometry3d& vehicle_to_world,
                 const Eigen::Vector3d& point_in_vehicle, const std::string& frame_id,
                 geometry_msgs::WrenchStamped* out);

/// The winch: one joint per payout end ("payout_1", ...): position = paid-out length (m),
/// velocity = rate (m/s), effort = tension at the payout element (N).
bool BuildWinch(const std::vector<double>& paid_out, const std::vector<double>& rates,
                const std::vector<double>& tensions, sensor_msgs::JointState* out);

/// A transform world → `child` at `position` (m) with identity rotation.
geometry_msgs::TransformStamped PointTransform(const std::string& world_frame,
                                               const std::string& child,
                                               const Eigen::Vector3d& position);

/// Guards tf against repeated stamps: Due(t) is true only when t is after the last stamp sent.
class StampGuard {
 public:
  bool Due(double stamp) {
    if (sent_ && !(stamp > last_)) return false;
    sent_ = true;
    last_ = stamp;
    return true;
  }
  void Reset() { sent_ = false; }

 private:
  bool sent_ = false;
  double last_ = 0.0;
};

/// The node's tf frames for a state: `prefix` + "node_N" for every `every`-th node (0: none)
/// plus the free end ("free_end": the last node of the first element chain not attached, see
/// FreeEndNode). Appended to `out`.
void BuildNodeTransforms(const model::Model& m, const model::State& s, const FrameMap& frames,
                         const std::string& world_frame, const std::string& prefix, int every,
                         int free_end_node, std::vector<geometry_msgs::TransformStamped>* out);

/// The free end: the last node (by number) with one element only that is neither in
/// `attached_nodes` (attached or moved) nor fixed in any component. 0 when there is none.
int FreeEndNode(const model::Model& m, const std::vector<int>& attached_nodes);

}  // namespace seadyn::rosnode
