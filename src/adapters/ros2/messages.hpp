#pragma once
// asvsim's quantities as ROS 2 messages (docs/ros2.md, Topics): stamps, headers,
// transforms, the laser scan, the sonar ping and the IMU. Pure builders: the
// adapter decides when and where each is written.

#include <random>
#include <string>

#include <builtin_interfacesPubSubTypes.h>
#include <geometry_msgsPubSubTypes.h>
#include <sensor_msgsPubSubTypes.h>
#include <std_msgsPubSubTypes.h>

#include "asvsim/adapters/ros2/ros2_adapter.hpp"
#include "asvsim/core/time.hpp"
#include "asvsim/io/ros2/frames.hpp"
#include "asvsim/sensors/laser.hpp"
#include "asvsim/sensors/sonar.hpp"
#include "asvsim/vessel/vessel.hpp"

namespace asvsim::ros2 {

/// The laser's minimum range as published (the UTM-30LX's) [m].
constexpr double kLaserRangeMinM = 0.1;

builtin_interfaces::msg::dds_::Time_ rosTime(SimTimeNs t_ns);
std_msgs::msg::dds_::Header_ header(SimTimeNs t_ns, const std::string& frame);
/// Sets a header in place (its frame_id keeps its buffer: no allocation per sample).
void setHeader(std_msgs::msg::dds_::Header_& h, SimTimeNs t_ns, const std::string& frame);
geometry_msgs::msg::dds_::Quaternion_ toMsg(const Quat& q);
geometry_msgs::msg::dds_::Vector3_ toMsg(const Vec3& v);
geometry_msgs::msg::dds_::TransformStamped_ transform(SimTimeNs t_ns, const std::string& parent,
                                                      const std::string& child, const Vec3& p, const Quat& q);

/// A scan as sensor_msgs/LaserScan in `frame` (REP-117 ranges, the hit kinds as
/// intensities), written into `msg` (reused from scan to scan: its arrays keep their memory).
void fillScan(const LaserParams& p, const LaserScan& scan, const std::string& frame, sensor_msgs::msg::dds_::LaserScan_& msg);

/// A sonar ping as a one-beam LaserScan: the beam's bearing (counter-clockwise), the
/// range of its nearest echo (+Inf: none), its bins as intensities (0 or 100, nearest
/// first), written into `msg` (reused).
void fillSonar(const SonarPing& ping, SimTimeNs now, const std::string& frame, sensor_msgs::msg::dds_::LaserScan_& msg);

/// The IMU from the true state: roll and pitch rates, acceleration and heave by finite
/// differences over the samples it was given (one per vessel; restart() after a reset).
class ImuFromState {
 public:
  /// The roll and pitch rates since the previous sample (0 for the first) [rad/s].
  double rollRate(const VesselState& st, double t_s) const { return rate(st.roll_rad, prev_roll_, t_s); }
  double pitchRate(const VesselState& st, double t_s) const { return rate(st.pitch_rad, prev_pitch_, t_s); }
  /// The sample at t_s into `imu`: orientation, rates (FLU) and specific force
  /// (acceleration less gravity, as an accelerometer reads it: +9.81 m/s^2 up at
  /// rest), incl. the wave's heave; then advance(st, t_s).
  void fill(const VesselState& st, const Quat& q, const Vec3& rates_flu, SimTimeNs now, double t_s,
            const std::string& frame, sensor_msgs::msg::dds_::Imu_& imu);
  /// Takes the sample at t_s as the previous one without building a message
  /// (nobody reads the IMU, but the differences must stay current).
  void advance(const VesselState& st, double t_s);
  void restart() { have_prev_ = false; }

 private:
  double rate(double now, double prev, double t_s) const {
    return have_prev_ && t_s > prev_t_s_ ? (now - prev) / (t_s - prev_t_s_) : 0.0;
  }
  double heaveRate(const VesselState& st, double t_s) const { return rate(st.heave_m, prev_heave_, t_s); }
  bool have_prev_ = false;
  double prev_t_s_ = 0.0, prev_roll_ = 0.0, prev_pitch_ = 0.0, prev_heave_ = 0.0, prev_heave_rate_ = 0.0;
  double prev_vn_ = 0.0, prev_ve_ = 0.0;
};

/// The IMU's noise of one sample: roll, pitch, yaw [rad], rates [rad/s] (FLU), specific force [m/s^2] (FLU).
struct ImuNoise {
  Vec3 rpy{}, rates{}, accel{};
};
/// Whether the options ask for IMU noise (any of the ros2.imu_*_std keys above 0).
bool imuNoisy(const Ros2Options& o);
/// One sample's noise, Gaussian with the options' standard deviations.
ImuNoise drawImuNoise(const Ros2Options& o, std::mt19937_64& rng);
/// The IMU message of `st` with noise `n` added and its covariances (the variances on the diagonals).
void addImuNoise(const Ros2Options& o, const VesselState& st, const ImuNoise& n, sensor_msgs::msg::dds_::Imu_& imu);

}  // namespace asvsim::ros2
