// asvsim's NED/FRD frames to ROS's ENU/FLU (REP-103, REP-105), and REP-117's laser ranges.

#include "asvsim/io/ros2/frames.hpp"

#include <cmath>
#include <limits>

#include "asvsim/core/units.hpp"

namespace asvsim::ros2 {

Vec3 nedToEnu(const Vec3& ned) { return {ned.y, ned.x, -ned.z}; }

Vec3 frdToFlu(const Vec3& frd) { return {frd.x, -frd.y, -frd.z}; }

double yawFromHeading(double heading_rad) { return wrapPi(kPi / 2.0 - heading_rad); }

double headingFromYaw(double yaw_rad) { return wrapTwoPi(kPi / 2.0 - yaw_rad); }

Quat quaternionFromRpy(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad / 2.0), sr = std::sin(roll_rad / 2.0);
  const double cp = std::cos(pitch_rad / 2.0), sp = std::sin(pitch_rad / 2.0);
  const double cy = std::cos(yaw_rad / 2.0), sy = std::sin(yaw_rad / 2.0);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy};
}

double yawFromQuaternion(const Quat& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quat orientationEnuFlu(double heading_rad, double roll_rad, double pitch_rad) {
  // FRD -> FLU flips y and z: roll keeps its sign, pitch and yaw change theirs (yaw also from north to east)
  return quaternionFromRpy(roll_rad, -pitch_rad, yawFromHeading(heading_rad));
}

float rep117Range(std::uint32_t range_mm, bool no_return, double range_min_m) {
  const double r_m = static_cast<double>(range_mm) / 1000.0;
  if (no_return) return std::numeric_limits<float>::infinity();
  if (!std::isfinite(r_m)) return std::numeric_limits<float>::quiet_NaN();
  if (r_m < range_min_m) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(r_m);
}

LaserRanges laserRanges(const std::vector<std::uint32_t>& ranges_mm, const std::vector<bool>& no_return, double fov_rad,
                        double range_min_m) {
  LaserRanges out;
  const std::size_t n = ranges_mm.size();
  out.angle_min_rad = static_cast<float>(-fov_rad / 2.0);
  out.angle_max_rad = static_cast<float>(fov_rad / 2.0);
  out.angle_increment_rad = n > 1 ? static_cast<float>(fov_rad / static_cast<double>(n - 1)) : 0.0f;
  out.ranges_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.ranges_m[i] = rep117Range(ranges_mm[i], i < no_return.size() && no_return[i], range_min_m);
  return out;
}

}  // namespace asvsim::ros2
