#pragma once
/// \file
/// The node's services: run_static, load_deck, reset, pause, run_mode, run_check (the node
/// advertises them on its service queue). Each takes the node's lock only to copy the live
/// model or to change it; the solves run outside it (services.h), so stepping never waits.

#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <mutex>

#include "seadyn/LoadDeck.h"
#include "seadyn/RunCheck.h"
#include "seadyn/RunMode.h"
#include "seadyn/RunStatic.h"
#include "seadyn/ros/live_session.h"
#include "seadyn/ros/params.h"

namespace seadyn::rosnode {

class ServiceHandlers {
 public:
  /// `mutex` guards `session`; both and `options` are kept (must outlive this). Advertises
  /// the latched ~mode_shapes and ~check_report on `pnh`.
  ServiceHandlers(std::mutex& mutex, LiveSession& session, const NodeOptions& options,
                  ::ros::NodeHandle& pnh);

  bool OnRunStatic(seadyn::RunStatic::Request& req, seadyn::RunStatic::Response& res);
  bool OnLoadDeck(seadyn::LoadDeck::Request& req, seadyn::LoadDeck::Response& res);
  bool OnReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool OnPause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  bool OnRunMode(seadyn::RunMode::Request& req, seadyn::RunMode::Response& res);
  bool OnRunCheck(seadyn::RunCheck::Request& req, seadyn::RunCheck::Response& res);

 private:
  std::mutex& mutex_;
  LiveSession& session_;
  const NodeOptions& options_;
  ::ros::Publisher mode_pub_, check_pub_;
};

}  // namespace seadyn::rosnode
