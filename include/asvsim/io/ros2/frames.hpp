#pragma once
/// \file
/// asvsim's frames to ROS 2's (pure math, no DDS, no Qt): the ROS 2 adapter
/// converts here, once (docs/ros2.md, "Frames").
///
/// asvsim's world frame is NED (x north, y east, z down) and its body frame
/// FRD (x forward, y starboard, z down), heading clockwise from north. ROS
/// uses ENU world frames (x east, y north, z up; REP-103, REP-105's map and
/// odom) and FLU body frames (x forward, y port, z up; REP-103's base_link),
/// yaw counter-clockwise from east.
///
/// | quantity            | asvsim (NED/FRD)          | ROS (ENU/FLU)                       |
/// |---------------------|---------------------------|-------------------------------------|
/// | position            | (north, east, down)       | (east, north, up) = (y, x, -z)      |
/// | heading / yaw       | psi, clockwise from north | yaw = pi/2 - psi (north: +90 deg)   |
/// | roll                | phi, starboard down       | roll = phi (about forward)          |
/// | pitch               | theta, bow up             | pitch = -theta (bow up is negative) |
/// | body velocity       | (u, v starboard, w down)  | (u, -v, -w)                         |
/// | body rates          | (p, q, r starboard)       | (p, -q, -r): a starboard turn < 0   |
/// | body acceleration   | (ax, ay, az) FRD          | (ax, -ay, -az)                      |
/// | laser beam i angle  | a_i ccw (already ROS's)   | angle_min + i * angle_increment     |
///
/// The Euler angles are ZYX (yaw, then pitch, then roll) in both conventions,
/// so the orientation quaternion of ROS is quaternionFromRpy(roll, -theta, pi/2 - psi).

#include <array>
#include <cstdint>
#include <vector>

namespace asvsim::ros2 {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// Unit quaternion (x, y, z, w) as geometry_msgs/Quaternion orders it.
struct Quat {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

/// A world position NED [m] as ENU [m].
Vec3 nedToEnu(const Vec3& ned);
/// A body vector FRD (velocity, rate, acceleration) as FLU.
Vec3 frdToFlu(const Vec3& frd);
/// ROS yaw (counter-clockwise from east, in (-pi, pi]) of an asvsim heading
/// (clockwise from north) [rad].
double yawFromHeading(double heading_rad);
/// Quaternion of ZYX Euler angles roll, pitch, yaw [rad] (tf2's setRPY).
Quat quaternionFromRpy(double roll_rad, double pitch_rad, double yaw_rad);
/// Yaw [rad] of a quaternion (ZYX), for goals given as poses.
double yawFromQuaternion(const Quat& q);
/// Orientation of base_link (FLU) in an ENU frame, from asvsim's heading,
/// roll (starboard down) and pitch (bow up) [rad].
Quat orientationEnuFlu(double heading_rad, double roll_rad, double pitch_rad);
/// asvsim's heading (clockwise from north, [0, 2 pi)) of a ROS yaw [rad].
double headingFromYaw(double yaw_rad);

/// sensor_msgs/LaserScan's ranges under REP-117: a beam with no return is
/// +Inf, a reading below range_min is -Inf (too close), a non-finite
/// reading is NaN; others are the range [m].
struct LaserRanges {
  float angle_min_rad = 0.0f, angle_max_rad = 0.0f, angle_increment_rad = 0.0f;
  std::vector<float> ranges_m;
};
/// One beam's range under REP-117 (as LaserRanges): +Inf for no return, -Inf
/// below range_min_m, NaN for a non-finite reading, else the range [m].
float rep117Range(std::uint32_t range_mm, bool no_return, double range_min_m);
/// Converts a scan of n beams over fov_rad (beam 0 on the right, asvsim's
/// a_0 = -fov/2): ranges_mm[i] and no_return[i] (true: nothing hit) per beam.
LaserRanges laserRanges(const std::vector<std::uint32_t>& ranges_mm, const std::vector<bool>& no_return, double fov_rad,
                        double range_min_m);

}  // namespace asvsim::ros2
