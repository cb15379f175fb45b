// The peer's type table: JSON of each sample, samples from command-line values.

#include "peer_types.hpp"

#include <cmath>
#include <cstdint>

extern "C" {
#include "builtin_interfaces.h"
#include "geometry_msgs.h"
#include "nav_msgs.h"
#include "rosgraph_msgs.h"
#include "sensor_msgs.h"
#include "std_msgs.h"
#include "tf2_msgs.h"
}

namespace asvsim::ros2peer {
namespace {

using nlohmann::json;

// NaN and infinities are not JSON: written as the strings "nan", "inf", "-inf"
// so REP-117's conventions stay visible
json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json time(const builtin_interfaces_msg_dds__Time_& t) { return {{"sec", t.sec}, {"nanosec", t.nanosec}}; }
json header(const std_msgs_msg_dds__Header_& h) {
  return {{"stamp", time(h.stamp)}, {"frame_id", h.frame_id ? h.frame_id : ""}};
}
json vector3(const geometry_msgs_msg_dds__Vector3_& v) { return {{"x", number(v.x)}, {"y", number(v.y)}, {"z", number(v.z)}}; }
json point(const geometry_msgs_msg_dds__Point_& v) { return {{"x", number(v.x)}, {"y", number(v.y)}, {"z", number(v.z)}}; }
json quaternion(const geometry_msgs_msg_dds__Quaternion_& q) {
  return {{"x", number(q.x)}, {"y", number(q.y)}, {"z", number(q.z)}, {"w", number(q.w)}};
}
json pose(const geometry_msgs_msg_dds__Pose_& p) {
  return {{"position", point(p.position)}, {"orientation", quaternion(p.orientation)}};
}
json twist(const geometry_msgs_msg_dds__Twist_& t) {
  return {{"linear", vector3(t.linear)}, {"angular", vector3(t.angular)}};
}
template <std::size_t N>
json array(const double (&a)[N]) {
  json out = json::array();
  for (double v : a) out.push_back(number(v));
  return out;
}
json floats(const dds_sequence_float& s) {
  json out = json::array();
  for (std::uint32_t i = 0; i < s._length; ++i) out.push_back(number(s._buffer[i]));
  return out;
}

json clockJson(const void* p) { return {{"clock", time(static_cast<const rosgraph_msgs_msg_dds__Clock_*>(p)->clock)}}; }
json timeJson(const void* p) { return time(*static_cast<const builtin_interfaces_msg_dds__Time_*>(p)); }
json float64Json(const void* p) { return {{"data", number(static_cast<const std_msgs_msg_dds__Float64_*>(p)->data)}}; }
json float32Json(const void* p) { return {{"data", number(static_cast<const std_msgs_msg_dds__Float32_*>(p)->data)}}; }
json uint32Json(const void* p) { return {{"data", static_cast<const std_msgs_msg_dds__UInt32_*>(p)->data}}; }
json boolJson(const void* p) { return {{"data", static_cast<const std_msgs_msg_dds__Bool_*>(p)->data}}; }
json stringJson(const void* p) {
  const char* s = static_cast<const std_msgs_msg_dds__String_*>(p)->data;
  return {{"data", s ? s : ""}};
}
json twistJson(const void* p) { return twist(*static_cast<const geometry_msgs_msg_dds__Twist_*>(p)); }
json vector3StampedJson(const void* p) {
  const auto* m = static_cast<const geometry_msgs_msg_dds__Vector3Stamped_*>(p);
  return {{"header", header(m->header)}, {"vector", vector3(m->vector)}};
}
json poseStampedJson(const void* p) {
  const auto* m = static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(p);
  return {{"header", header(m->header)}, {"pose", pose(m->pose)}};
}
json pathJson(const void* p) {
  const auto* m = static_cast<const nav_msgs_msg_dds__Path_*>(p);
  json poses = json::array();
  for (std::uint32_t i = 0; i < m->poses._length; ++i) {
    const auto& ps = m->poses._buffer[i];
    poses.push_back({{"header", header(ps.header)}, {"pose", pose(ps.pose)}});
  }
  return {{"header", header(m->header)}, {"poses", poses}};
}
json odometryJson(const void* p) {
  const auto* m = static_cast<const nav_msgs_msg_dds__Odometry_*>(p);
  return {{"header", header(m->header)},
          {"child_frame_id", m->child_frame_id ? m->child_frame_id : ""},
          {"pose", {{"pose", pose(m->pose.pose)}, {"covariance", array(m->pose.covariance)}}},
          {"twist", {{"twist", twist(m->twist.twist)}, {"covariance", array(m->twist.covariance)}}}};
}
json navSatFixJson(const void* p) {
  const auto* m = static_cast<const sensor_msgs_msg_dds__NavSatFix_*>(p);
  return {{"header", header(m->header)},
          {"status", {{"status", m->status.status}, {"service", m->status.service}}},
          {"latitude", number(m->latitude)},
          {"longitude", number(m->longitude)},
          {"altitude", number(m->altitude)},
          {"position_covariance", array(m->position_covariance)},
          {"position_covariance_type", m->position_covariance_type}};
}
json imuJson(const void* p) {
  const auto* m = static_cast<const sensor_msgs_msg_dds__Imu_*>(p);
  return {{"header", header(m->header)},
          {"orientation", quaternion(m->orientation)},
          {"orientation_covariance", array(m->orientation_covariance)},
          {"angular_velocity", vector3(m->angular_velocity)},
          {"angular_velocity_covariance", array(m->angular_velocity_covariance)},
          {"linear_acceleration", vector3(m->linear_acceleration)},
          {"linear_acceleration_covariance", array(m->linear_acceleration_covariance)}};
}
json laserScanJson(const void* p) {
  const auto* m = static_cast<const sensor_msgs_msg_dds__LaserScan_*>(p);
  return {{"header", header(m->header)},         {"angle_min", number(m->angle_min)},
          {"angle_max", number(m->angle_max)},   {"angle_increment", number(m->angle_increment)},
          {"time_increment", number(m->time_increment)}, {"scan_time", number(m->scan_time)},
          {"range_min", number(m->range_min)},   {"range_max", number(m->range_max)},
          {"ranges", floats(m->ranges)},         {"intensities", floats(m->intensities)}};
}
json rangeJson(const void* p) {
  const auto* m = static_cast<const sensor_msgs_msg_dds__Range_*>(p);
  return {{"header", header(m->header)},          {"radiation_type", m->radiation_type},
          {"field_of_view", number(m->field_of_view)}, {"min_range", number(m->min_range)},
          {"max_range", number(m->max_range)},    {"range", number(m->range)}};
}
json tfJson(const void* p) {
  const auto* m = static_cast<const tf2_msgs_msg_dds__TFMessage_*>(p);
  json out = json::array();
  for (std::uint32_t i = 0; i < m->transforms._length; ++i) {
    const auto& t = m->transforms._buffer[i];
    out.push_back({{"header", header(t.header)},
                   {"child_frame_id", t.child_frame_id ? t.child_frame_id : ""},
                   {"transform",
                    {{"translation", vector3(t.transform.translation)}, {"rotation", quaternion(t.transform.rotation)}}}});
  }
  return {{"transforms", out}};
}

bool float64From(const std::vector<double>& v, void* p) {
  if (v.size() != 1) return false;
  static_cast<std_msgs_msg_dds__Float64_*>(p)->data = v[0];
  return true;
}
bool float32From(const std::vector<double>& v, void* p) {
  if (v.size() != 1) return false;
  static_cast<std_msgs_msg_dds__Float32_*>(p)->data = static_cast<float>(v[0]);
  return true;
}
bool uint32From(const std::vector<double>& v, void* p) {
  if (v.size() != 1 || v[0] < 0 || v[0] > 4294967295.0 || v[0] != std::floor(v[0])) return false;
  static_cast<std_msgs_msg_dds__UInt32_*>(p)->data = static_cast<std::uint32_t>(v[0]);
  return true;
}
bool boolFrom(const std::vector<double>& v, void* p) {
  if (v.size() != 1 || (v[0] != 0 && v[0] != 1)) return false;
  static_cast<std_msgs_msg_dds__Bool_*>(p)->data = v[0] == 1;
  return true;
}
bool twistFrom(const std::vector<double>& v, void* p) {
  if (v.size() != 6) return false;
  auto* m = static_cast<geometry_msgs_msg_dds__Twist_*>(p);
  m->linear = {v[0], v[1], v[2]};
  m->angular = {v[3], v[4], v[5]};
  return true;
}
// PoseStamped goal: x,y (map, ENU metres); the frame "map", the stamp zero, identity orientation
bool poseStampedFrom(const std::vector<double>& v, void* p) {
  if (v.size() != 2) return false;
  auto* m = static_cast<geometry_msgs_msg_dds__PoseStamped_*>(p);
  static char map[] = "map";
  m->header.frame_id = map;
  m->pose.position = {v[0], v[1], 0.0};
  m->pose.orientation = {0.0, 0.0, 0.0, 1.0};
  return true;
}

const PeerType kTypes[] = {
    {"rosgraph_msgs::msg::dds_::Clock_", &rosgraph_msgs_msg_dds__Clock__desc, clockJson, nullptr, ""},
    {"builtin_interfaces::msg::dds_::Time_", &builtin_interfaces_msg_dds__Time__desc, timeJson, nullptr, ""},
    {"std_msgs::msg::dds_::Float64_", &std_msgs_msg_dds__Float64__desc, float64Json, float64From, "DATA"},
    {"std_msgs::msg::dds_::Float32_", &std_msgs_msg_dds__Float32__desc, float32Json, float32From, "DATA"},
    {"std_msgs::msg::dds_::UInt32_", &std_msgs_msg_dds__UInt32__desc, uint32Json, uint32From, "DATA (0..4294967295)"},
    {"std_msgs::msg::dds_::Bool_", &std_msgs_msg_dds__Bool__desc, boolJson, boolFrom, "0 or 1"},
    {"std_msgs::msg::dds_::String_", &std_msgs_msg_dds__String__desc, stringJson, nullptr, ""},
    {"geometry_msgs::msg::dds_::Twist_", &geometry_msgs_msg_dds__Twist__desc, twistJson, twistFrom,
     "LX,LY,LZ,AX,AY,AZ (m/s, rad/s; FLU)"},
    {"geometry_msgs::msg::dds_::Vector3Stamped_", &geometry_msgs_msg_dds__Vector3Stamped__desc, vector3StampedJson,
     nullptr, ""},
    {"geometry_msgs::msg::dds_::PoseStamped_", &geometry_msgs_msg_dds__PoseStamped__desc, poseStampedJson,
     poseStampedFrom, "X,Y (map frame, ENU metres)"},
    {"nav_msgs::msg::dds_::Odometry_", &nav_msgs_msg_dds__Odometry__desc, odometryJson, nullptr, ""},
    {"nav_msgs::msg::dds_::Path_", &nav_msgs_msg_dds__Path__desc, pathJson, nullptr, ""},
    {"sensor_msgs::msg::dds_::NavSatFix_", &sensor_msgs_msg_dds__NavSatFix__desc, navSatFixJson, nullptr, ""},
    {"sensor_msgs::msg::dds_::Imu_", &sensor_msgs_msg_dds__Imu__desc, imuJson, nullptr, ""},
    {"sensor_msgs::msg::dds_::LaserScan_", &sensor_msgs_msg_dds__LaserScan__desc, laserScanJson, nullptr, ""},
    {"sensor_msgs::msg::dds_::Range_", &sensor_msgs_msg_dds__Range__desc, rangeJson, nullptr, ""},
    {"tf2_msgs::msg::dds_::TFMessage_", &tf2_msgs_msg_dds__TFMessage__desc, tfJson, nullptr, ""},
};

}  // namespace

const PeerType* findType(const std::string& dds_name) {
  for (const PeerType& t : kTypes)
    if (dds_name == t.dds_name) return &t;
  return nullptr;
}

std::vector<std::string> typeNames() {
  std::vector<std::string> out;
  for (const PeerType& t : kTypes) out.push_back(std::string(t.dds_name) + (t.from_values ? " (pub: " + std::string(t.value_help) + ")" : ""));
  return out;
}

}  // namespace asvsim::ros2peer
