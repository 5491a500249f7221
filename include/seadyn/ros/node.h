#pragma once
/// \file
/// seadyn_node: the live SEADYN model as a ROS node (also the nodelet seadyn/SeadynNodelet).
/// The wiring: parameters (params.h), subscriptions, timers and service registration. The
/// live model between callbacks is a LiveSession (live_session.h: the clock, sim_clock.h; the
/// inputs, live_inputs.h; the outputs, state_publisher.h; diagnostics.h); the services are
/// service_handlers.h over services.h; message conversion is msg_conversion.h. The topics,
/// services and parameters are listed in config/seadyn.yaml and the README.
///
/// Threads: inputs and stepping run on the node handle's queue (a timer at ~publish_rate, or
/// back to back when ~realtime is false; under use_sim_time with ~realtime, every /clock
/// message, see below); services run on their own queue and thread, and solve on copies outside
/// the model lock, so stepping never waits for an analysis.
///
/// Simulation time (use_sim_time, ~realtime true): the node subscribes to /clock itself and
/// handles every message in order (a timer's events coalesce, and which do depends on the
/// scheduler). The first message is the origin t0; each grid time t0 + k/~publish_rate the clock
/// reaches (within 1 µs) is one LiveModel::AdvanceTo to exactly sim_base + k·period and one
/// published state, so the same /clock sequence with the same inputs gives the same states bit
/// for bit. A clock going backwards resets the model (the next message is the new origin).
///
/// A failed step (the stepper's section 10.3 message, e.g. DYNAMIC SOLUTION DOES NOT CONVERGE
/// ...): the last good state is kept and published with status FAILED and that message, the
/// solver diagnostics are ERROR "solver failed: <message>; the last good state (t = ... s) is
/// kept", and the clock is re-based at the failed time so each later period retries one period
/// from the held state with the inputs of then (the solver time then lags the clock).

#include <memory>

namespace ros {
class NodeHandle;
}  // namespace ros

namespace seadyn::rosnode {

class SeadynNode {
 public:
  /// `nh` the public handle (inputs by absolute name), `pnh` the private one (~ names).
  SeadynNode(const ::ros::NodeHandle& nh, const ::ros::NodeHandle& pnh);
  ~SeadynNode();
  SeadynNode(const SeadynNode&) = delete;
  SeadynNode& operator=(const SeadynNode&) = delete;
  /// False when the start-up failed (parameters or deck); the node then publishes nothing.
  bool ok() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seadyn::rosnode
