#pragma once
/// \file
/// The work of the node's services (run_static, run_mode, run_check, load_deck): checking a
/// request, solving on a copy of the live model taken under the node's lock (so stepping never
/// waits) and filling the response. Free functions, no ROS runtime: the node does the locking,
/// the publishing and what changes the live model (reset, pause, adopting a result).
/// Responses are in SI and the world frame (frames.h); a bad request is `success` false with a
/// message, never a failed service call.

#include <visualization_msgs/MarkerArray.h>

#include <optional>
#include <string>
#include <vector>

#include "seadyn/LoadDeck.h"
#include "seadyn/RunCheck.h"
#include "seadyn/RunMode.h"
#include "seadyn/RunStatic.h"
#include "seadyn/deck/sao_records.h"
#include "seadyn/model/model.h"
#include "seadyn/model/state.h"
#include "seadyn/ros/frames.h"
#include "seadyn/ros/live_model.h"
#include "seadyn/ros/outputs.h"
#include "seadyn/ros/params.h"
#include "seadyn/solve/static_solver.h"

namespace seadyn::rosnode {

/// A fraction of the cable's extent: run_mode's drawn amplitude when the request gives none.
constexpr double kDefaultModeAmplitude = 0.1;

/// Copies of the live model a service solves on.
struct ModelSnapshot {
  std::optional<model::Model> model;
  model::State state;  ///< the live state (run_static: its start state)
  FrameMap frames;
  int generation = 0;  ///< the node's model generation when copied (run_static's adopt)
};

/// `parts` joined with "; ".
std::string Join(const std::vector<std::string>& parts);
/// Appends `part` to `message`, after "; " unless `message` is empty.
void AppendMessage(std::string* message, const std::string& part);

/// Starts the live model of deck text `text` (named `name` in diagnostics) with the node's
/// `options` (solver, dt, INIT, attachments). nullopt with `report` saying why: the deck's
/// errors, or "~attachments: node 12 is not in the deck (11 nodes)".
std::optional<LiveModel> StartLiveModel(const NodeOptions& options, const std::string& text,
                                        const std::string& name, StartupReport* report);

/// load_deck: the deck text and its name ("<load_deck text>" or the path). False with `res`
/// filled when the file cannot be read.
bool ReadLoadDeck(const seadyn::LoadDeck::Request& req, std::string* text, std::string* name,
                  seadyn::LoadDeck::Response* res);
/// load_deck's response for a deck that did not start: every error with its position, the
/// first as the message, "(the old model keeps running)".
void FailLoadDeck(const StartupReport& report, seadyn::LoadDeck::Response* res);

/// run_static: the request as a StaticRequest without its loads. False with `res` filled
/// (success false, status "failed") for a bad analysis or method or unequal load lists.
bool ParseRunStatic(const seadyn::RunStatic::Request& req, StaticRequest* request,
                    seadyn::RunStatic::Response* res);
/// Adds the request's loads (N, world axes) in deck units. False with `res` filled for a
/// non-finite one.
bool AddRunStaticLoads(const seadyn::RunStatic::Request& req, const FrameMap& frames,
                       StaticRequest* request, seadyn::RunStatic::Response* res);
/// Solves `request` on the snapshot (its state the start) and fills `res` (status, messages,
/// every node's position and element's tension). Returns the result (its state to adopt).
analysis::AnalysisOutput SolveRunStatic(const ModelSnapshot& snapshot, const StaticRequest& request,
                                        seadyn::RunStatic::Response* res);

/// run_mode: false with `res` filled for a negative mode count or a bad amplitude.
bool CheckRunMode(const seadyn::RunMode::Request& req, seadyn::RunMode::Response* res);
/// Solves the modes about the snapshot's state (or a fresh LIVE equilibrium from it) with
/// `held_nodes` fixed and fills `res`. True when `shapes` holds the mode shapes to publish
/// (MarkerOptions `markers`, frame `world_frame`, stamps unset); false when the solve failed
/// (`res` says why) or the shapes could not be drawn (noted in the message).
bool SolveRunMode(const ModelSnapshot& snapshot, const std::vector<int>& held_nodes,
                  const MarkerOptions& markers, const std::string& world_frame,
                  const seadyn::RunMode::Request& req, seadyn::RunMode::Response* res,
                  visualization_msgs::MarkerArray* shapes);

/// run_check: the requests parsed into `sao` (none: left for the deck's CHEK). False with
/// `res` filled (the parser's messages) for a bad one.
bool ParseRunCheck(const seadyn::RunCheck::Request& req, deck::Sao* sao,
                   seadyn::RunCheck::Response* res);
/// Runs the checks of `sao` on the snapshot's state and fills `res`; true on success (then
/// `res.report` is the table to publish).
bool SolveRunCheck(const ModelSnapshot& snapshot, const deck::Sao& sao,
                   seadyn::RunCheck::Response* res);

}  // namespace seadyn::rosnode
