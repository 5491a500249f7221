#include "seadyn/ros/service_handlers.h"

#include <ros/console.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seadyn/ros/services.h"

namespace seadyn::rosnode {

ServiceHandlers::ServiceHandlers(std::mutex& mutex, LiveSession& session,
                                 const NodeOptions& options, ::ros::NodeHandle& pnh)
    : mutex_(mutex), session_(session), options_(options) {
  mode_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("mode_shapes", 1, true);
  check_pub_ = pnh.advertise<std_msgs::String>("check_report", 1, true);
}

bool ServiceHandlers::OnRunStatic(seadyn::RunStatic::Request& req,
                                  seadyn::RunStatic::Response& res) {
  StaticRequest r;
  if (!ParseRunStatic(req, &r, &res)) return true;
  ModelSnapshot snapshot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot = session_.Snapshot(session_.live().StaticStart(r));
  }
  if (!AddRunStaticLoads(req, snapshot.frames, &r, &res)) return true;
  const analysis::AnalysisOutput result = SolveRunStatic(snapshot, r, &res);
  if (req.adopt && res.success) {
    std::lock_guard<std::mutex> lock(mutex_);
    session_.AdoptStatic(result.state, snapshot.generation, &res.message);
  }
  return true;
}

bool ServiceHandlers::OnLoadDeck(seadyn::LoadDeck::Request& req, seadyn::LoadDeck::Response& res) {
  std::string text, name;
  if (!ReadLoadDeck(req, &text, &name, &res)) return true;
  StartupReport report;
  std::optional<LiveModel> created = StartLiveModel(options_, text, name, &report);
  if (!created) {
    FailLoadDeck(report, &res);
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  session_.Replace(std::move(*created));
  const model::Model& m = session_.live().model();
  res.success = true;
  res.message = "loaded " + name + ": " + std::to_string(m.node_count()) + " nodes, " +
                std::to_string(m.element_count()) + " elements";
  ROS_INFO("seadyn_node: %s", res.message.c_str());
  return true;
}

bool ServiceHandlers::OnReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  session_.Reset();
  res.success = true;
  res.message = "reset to the start-up state";
  return true;
}

bool ServiceHandlers::OnPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  session_.SetPaused(req.data);
  res.success = true;
  res.message = session_.paused() ? "paused" : "running";
  return true;
}

bool ServiceHandlers::OnRunMode(seadyn::RunMode::Request& req, seadyn::RunMode::Response& res) {
  if (!CheckRunMode(req, &res)) return true;
  ModelSnapshot snapshot;
  std::vector<int> held;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot = session_.Snapshot(session_.live().state());
    held = session_.live().held_nodes();
  }
  visualization_msgs::MarkerArray shapes;
  if (SolveRunMode(snapshot, held, options_.markers, options_.world_frame, req, &res, &shapes)) {
    const ::ros::Time now = ::ros::Time::now();
    for (auto& mk : shapes.markers) mk.header.stamp = now;
    mode_pub_.publish(shapes);
  }
  return true;
}

bool ServiceHandlers::OnRunCheck(seadyn::RunCheck::Request& req, seadyn::RunCheck::Response& res) {
  deck::Sao sao;
  if (!ParseRunCheck(req, &sao, &res)) return true;
  ModelSnapshot snapshot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const LiveModel& live = session_.live();
    if (req.requests.empty()) {
      if (!live.deck_check()) {
        res.message = "no requests given and the deck has no CHEK subanalysis";
        return true;
      }
      sao = *live.deck_check();
    }
    snapshot = session_.Snapshot(live.state());
  }
  if (!SolveRunCheck(snapshot, sao, &res)) return true;
  std_msgs::String text;
  text.data = res.report;
  check_pub_.publish(text);
  return true;
}

}  // namespace seadyn::rosnode
