#include "seadyn/ros/params.h"

#include <ros/ros.h>

#include <cmath>

namespace seadyn::rosnode {
namespace {

bool ToDouble(const XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v));
    return true;
  }
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v));
    return true;
  }
  return false;
}

bool ToVector3(const XmlRpc::XmlRpcValue& v, Eigen::Vector3d* out) {
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!ToDouble(const_cast<XmlRpc::XmlRpcValue&>(v)[i], &(*out)[i])) return false;
  }
  return out->allFinite();
}

bool GetDoubles(::ros::NodeHandle& nh, const std::string& name, std::vector<double>* out) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(name, v)) return false;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) return false;
  out->clear();
  for (int i = 0; i < v.size(); ++i) {
    double d = 0.0;
    if (!ToDouble(v[i], &d)) return false;
    out->push_back(d);
  }
  return true;
}

std::string Str(const XmlRpc::XmlRpcValue& v) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeString
             ? static_cast<std::string>(const_cast<XmlRpc::XmlRpcValue&>(v))
             : std::string();
}

}  // namespace

std::string DefaultDeckPath() { return SEADYN_DEFAULT_DECK; }

bool NodeOptions::IsValid(std::string* why) const {
  if (!units.IsValid(why)) return false;
  if (!(std::isfinite(publish_rate) && publish_rate > 0.0 && publish_rate <= 1000.0)) {
    if (why) *why = "~publish_rate must be in (0, 1000] Hz";
    return false;
  }
  if (!(std::isfinite(dt) && dt >= 0.0)) {
    if (why) *why = "~dt must be >= 0 (0: the deck's or estimated)";
    return false;
  }
  if (world_frame.empty()) {
    if (why) *why = "~world_frame must not be empty";
    return false;
  }
  if (!(payout_stops.min_length <= payout_stops.max_length)) {
    if (why) *why = "~payout_min_length must not exceed ~payout_max_length";
    return false;
  }
  if (!(markers.tension_max > markers.tension_min)) {
    if (why) *why = "~tension_max must exceed ~tension_min";
    return false;
  }
  if (!(markers.line_width > 0.0 && std::isfinite(markers.line_width))) {
    if (why) *why = "~line_width must be a positive number of metres";
    return false;
  }
  if (!(markers.body_scale > 0.0 && std::isfinite(markers.body_scale)) ||
      !(markers.min_body_diameter >= 0.0 && std::isfinite(markers.min_body_diameter))) {
    if (why) *why = "~body_scale must be > 0 and ~min_body_diameter >= 0 (m)";
    return false;
  }
  for (const AttachmentSpec& a : attachments) {
    if (a.node <= 0) {
      if (why) *why = "~attachments: every entry needs a deck node number (node: N > 0)";
      return false;
    }
    if (a.source != AttachmentSource::kTf && a.topic.empty()) {
      if (why) *why = "~attachments: node " + std::to_string(a.node) + " needs a topic";
      return false;
    }
    if (a.source == AttachmentSource::kTf && a.frame.empty()) {
      if (why) *why = "~attachments: node " + std::to_string(a.node) + " (tf) needs a frame";
      return false;
    }
  }
  return true;
}

bool LoadNodeOptions(::ros::NodeHandle& pnh, NodeOptions* o, std::string* why) {
  pnh.param<std::string>("deck", o->deck, DefaultDeckPath());
  pnh.param<std::string>("deck_text", o->deck_text, "");
  std::string solver;
  pnh.param<std::string>("solver", solver, "Newmark");
  if (!ParseSolverChoice(solver, &o->solver)) {
    if (why) *why = "~solver must be deck, DIM, Newmark or TSSS, got '" + solver + "'";
    return false;
  }
  pnh.param("dt", o->dt, 0.0);
  pnh.param("apply_init", o->apply_init, true);
  // The shipped default deck (example 8.1) is in inches and pounds: with neither ~deck nor
  // ~deck_text given, the units default to those, so `rosrun seadyn seadyn_node` shows it in
  // metres and newtons; any deck the user names defaults to SI.
  const bool default_deck = !pnh.hasParam("deck") && o->deck_text.empty();
  pnh.param("length_unit", o->units.length, default_deck ? 0.0254 : 1.0);
  pnh.param("force_unit", o->units.force, default_deck ? 4.448222 : 1.0);
  std::vector<double> values;
  if (pnh.hasParam("deck_rotation")) {
    Eigen::Matrix3d r;
    if (!GetDoubles(pnh, "deck_rotation", &values) || !ParseRotation(values, &r, why)) {
      if (why && why->empty()) *why = "~deck_rotation must be a list of numbers";
      return false;
    }
    o->rotation = r;
  }
  if (pnh.hasParam("world_offset")) {
    if (!GetDoubles(pnh, "world_offset", &values) || values.size() != 3) {
      if (why) *why = "~world_offset must be [x, y, z] (m)";
      return false;
    }
    o->world_offset = Eigen::Vector3d(values[0], values[1], values[2]);
  }
  pnh.param<std::string>("world_frame", o->world_frame, "world");
  pnh.param<std::string>("tf_prefix", o->tf_prefix, "seadyn/");
  pnh.param("publish_rate", o->publish_rate, 50.0);
  pnh.param("realtime", o->realtime, true);
  pnh.param("start_paused", o->start_paused, false);
  pnh.param("tf_node_every", o->tf_node_every, 0);
  pnh.param("input_timeout", o->gate.timeout, 1.0);
  pnh.param("max_jump", o->gate.max_jump, 5.0);
  pnh.param("max_speed", o->gate.max_speed, 50.0);
  pnh.param("max_magnitude", o->gate.max_magnitude, 1e6);
  pnh.param("odometry_twist_in_child_frame", o->odometry_twist_in_child_frame, true);
  pnh.param("payout_min_length", o->payout_stops.min_length, -1e30);
  pnh.param("payout_max_length", o->payout_stops.max_length, 1e30);
  pnh.param("tension_min", o->markers.tension_min, 0.0);
  pnh.param("tension_max", o->markers.tension_max, 5000.0);
  pnh.param("line_width", o->markers.line_width, 0.05);
  pnh.param("body_scale", o->markers.body_scale, 1.0);
  pnh.param("min_body_diameter", o->markers.min_body_diameter, 0.2);
  pnh.param("show_seabed", o->markers.seabed, true);
  if (pnh.hasParam("current_profile")) {
    if (!GetDoubles(pnh, "current_profile", &values)) {
      if (why) *why = "~current_profile must be a list of numbers (depth, factor pairs)";
      return false;
    }
    if (!o->current_profile.Parse(values, why)) return false;
  }
  if (pnh.hasParam("attachment_offset")) {
    if (!GetDoubles(pnh, "attachment_offset", &values) || values.size() != 3) {
      if (why) *why = "~attachment_offset must be [x, y, z] (m)";
      return false;
    }
    o->attachment_offset = Eigen::Vector3d(values[0], values[1], values[2]);
  }
  XmlRpc::XmlRpcValue list;
  if (pnh.getParam("attachments", list)) {
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      if (why) *why = "~attachments must be a list of {node, source, topic | frame, link, offset}";
      return false;
    }
    std::string urdf;
    for (int i = 0; i < list.size(); ++i) {
      XmlRpc::XmlRpcValue& e = list[i];
      if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct || !e.hasMember("node") ||
          e["node"].getType() != XmlRpc::XmlRpcValue::TypeInt) {
        if (why)
          *why = "~attachments entry " + std::to_string(i + 1) + " needs node: <deck node number>";
        return false;
      }
      AttachmentSpec a;
      a.node = static_cast<int>(e["node"]);
      const std::string source = e.hasMember("source") ? Str(e["source"]) : "tf";
      if (!ParseAttachmentSource(source, &a.source)) {
        if (why)
          *why = "~attachments entry " + std::to_string(i + 1) +
                 ": source must be odometry, pose or tf, got '" + source + "'";
        return false;
      }
      if (e.hasMember("topic")) a.topic = Str(e["topic"]);
      if (e.hasMember("frame")) a.frame = Str(e["frame"]);
      if (e.hasMember("link")) a.link = Str(e["link"]);
      a.offset = o->attachment_offset;
      if (e.hasMember("offset") && !ToVector3(e["offset"], &a.offset)) {
        if (why)
          *why = "~attachments entry " + std::to_string(i + 1) + ": offset must be [x, y, z] (m)";
        return false;
      }
      if (!a.link.empty()) {
        if (urdf.empty() && !pnh.getParam("robot_description", urdf)) {
          ::ros::NodeHandle parent;
          parent.getParam("robot_description", urdf);
        }
        std::string base;
        if (!FixedLinkOffset(urdf, a.link, a.frame, &a.link_in_vehicle, &base, why)) return false;
        if (a.frame.empty()) a.frame = base;
      }
      o->attachments.push_back(a);
    }
  }
  return o->IsValid(why);
}

}  // namespace seadyn::rosnode
