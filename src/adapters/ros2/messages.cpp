// asvsim's quantities as ROS 2 messages (messages.hpp).

#include "messages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "asvsim/core/units.hpp"

namespace asvsim::ros2 {

namespace gm = geometry_msgs::msg::dds_;
namespace sm = sensor_msgs::msg::dds_;
namespace stdm = std_msgs::msg::dds_;

builtin_interfaces::msg::dds_::Time_ rosTime(SimTimeNs t_ns) {
  builtin_interfaces::msg::dds_::Time_ t;
  const std::int64_t ns = std::max<std::int64_t>(t_ns, 0);
  t.sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  t.nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
  return t;
}

stdm::Header_ header(SimTimeNs t_ns, const std::string& frame) {
  stdm::Header_ h;
  setHeader(h, t_ns, frame);
  return h;
}

void setHeader(stdm::Header_& h, SimTimeNs t_ns, const std::string& frame) {
  h.stamp(rosTime(t_ns));
  if (h.frame_id() != frame) h.frame_id() = frame;
}

gm::Quaternion_ toMsg(const Quat& q) {
  gm::Quaternion_ m;
  m.x(q.x);
  m.y(q.y);
  m.z(q.z);
  m.w(q.w);
  return m;
}

gm::Vector3_ toMsg(const Vec3& v) {
  gm::Vector3_ m;
  m.x(v.x);
  m.y(v.y);
  m.z(v.z);
  return m;
}

gm::TransformStamped_ transform(SimTimeNs t_ns, const std::string& parent, const std::string& child, const Vec3& p,
                                const Quat& q) {
  gm::TransformStamped_ t;
  t.header(header(t_ns, parent));
  t.child_frame_id(child);
  t.transform().translation(toMsg(p));
  t.transform().rotation(toMsg(q));
  return t;
}

void fillScan(const LaserParams& p, const LaserScan& scan, const std::string& frame, sm::LaserScan_& msg) {
  const std::size_t n = scan.ranges_mm.size();
  setHeader(msg.header(), scan.stamp_ns, frame);
  msg.angle_min(static_cast<float>(-p.fov_rad / 2.0));
  msg.angle_max(static_cast<float>(p.fov_rad / 2.0));
  msg.angle_increment(n > 1 ? static_cast<float>(p.fov_rad / static_cast<double>(n - 1)) : 0.0f);
  msg.time_increment(0.0f);  // every beam of a scan is taken at one instant
  msg.scan_time(static_cast<float>(p.rate_hz > 0.0 ? 1.0 / p.rate_hz : 0.0));
  msg.range_min(static_cast<float>(kLaserRangeMinM));
  msg.range_max(static_cast<float>(p.max_range_m));
  std::vector<float>& ranges = msg.ranges();
  std::vector<float>& intensities = msg.intensities();
  ranges.resize(n);
  intensities.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool none = i < scan.hits.size() && scan.hits[i] == LaserHit::kNone;
    ranges[i] = rep117Range(scan.ranges_mm[i], none, kLaserRangeMinM);
    intensities[i] = i < scan.hits.size() ? static_cast<float>(scan.hits[i]) : 0.0f;
  }
}

void fillSonar(const SonarPing& ping, SimTimeNs now, const std::string& frame, sm::LaserScan_& msg) {
  setHeader(msg.header(), now, frame);
  const float a = static_cast<float>(-ping.bearing_rad);
  msg.angle_min(a);
  msg.angle_max(a);
  msg.angle_increment(0.0f);
  msg.range_min(0.0f);
  msg.range_max(static_cast<float>(ping.range_m));
  float range = std::numeric_limits<float>::infinity();
  const std::size_t n = ping.bins.size();
  for (std::size_t i = 0; i < n; ++i)
    if (ping.bins[i] > 0) {
      range = static_cast<float>(ping.range_m * (static_cast<double>(i) + 0.5) / static_cast<double>(n));
      break;
    }
  msg.ranges().assign(1, range);
  std::vector<float>& bins = msg.intensities();
  bins.resize(n);
  for (std::size_t i = 0; i < n; ++i) bins[i] = static_cast<float>(ping.bins[i]);
}

void ImuFromState::fill(const VesselState& st, const Quat& q, const Vec3& rates_flu, SimTimeNs now, double t_s,
                        const std::string& frame, sm::Imu_& imu) {
  double an = 0.0, ae = 0.0, ad = 0.0;
  if (have_prev_ && t_s > prev_t_s_) {
    const double dt = t_s - prev_t_s_;
    an = (st.vn_mps - prev_vn_) / dt;
    ae = (st.ve_mps - prev_ve_) / dt;
    ad = -(heaveRate(st, t_s) - prev_heave_rate_) / dt;
  }
  // specific force in NED, then into the body (FRD: R^T with R = Rz(psi) Ry(theta) Rx(phi)), then FLU
  const double fn = an, fe = ae, fd = ad - kGravity;
  const double cps = std::cos(st.psi_rad), sps = std::sin(st.psi_rad);
  const double cth = std::cos(st.pitch_rad), sth = std::sin(st.pitch_rad);
  const double cph = std::cos(st.roll_rad), sph = std::sin(st.roll_rad);
  const double x1 = cps * fn + sps * fe, y1 = -sps * fn + cps * fe, z1 = fd;  // Rz^T
  const double x2 = cth * x1 - sth * z1, z2 = sth * x1 + cth * z1;           // Ry^T
  const double y3 = cph * y1 + sph * z2, z3 = -sph * y1 + cph * z2;          // Rx^T
  setHeader(imu.header(), now, frame);
  imu.orientation(toMsg(q));
  imu.angular_velocity(toMsg(rates_flu));
  imu.linear_acceleration(toMsg(frdToFlu({x2, y3, z3})));
  advance(st, t_s);
}

void ImuFromState::advance(const VesselState& st, double t_s) {
  // heave rate as fill() used it: 0 for the first sample
  prev_heave_rate_ = heaveRate(st, t_s);
  have_prev_ = true;
  prev_t_s_ = t_s;
  prev_roll_ = st.roll_rad;
  prev_pitch_ = st.pitch_rad;
  prev_heave_ = st.heave_m;
  prev_vn_ = st.vn_mps;
  prev_ve_ = st.ve_mps;
}

bool imuNoisy(const Ros2Options& o) {
  return o.imu_gyro_std_dps > 0.0 || o.imu_accel_std_mps2 > 0.0 || o.imu_orientation_std_deg > 0.0;
}

ImuNoise drawImuNoise(const Ros2Options& o, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto vec = [&](double std) { return Vec3{std * unit(rng), std * unit(rng), std * unit(rng)}; };
  ImuNoise n;
  n.rpy = vec(degToRad(o.imu_orientation_std_deg));
  n.rates = vec(degToRad(o.imu_gyro_std_dps));
  n.accel = vec(o.imu_accel_std_mps2);
  return n;
}

void addImuNoise(const Ros2Options& o, const VesselState& st, const ImuNoise& n, sm::Imu_& imu) {
  imu.orientation(toMsg(quaternionFromRpy(st.roll_rad + n.rpy.x, -st.pitch_rad + n.rpy.y, yawFromHeading(st.psi_rad) + n.rpy.z)));
  const auto& w = imu.angular_velocity();
  imu.angular_velocity(toMsg(Vec3{w.x() + n.rates.x, w.y() + n.rates.y, w.z() + n.rates.z}));
  const auto& a = imu.linear_acceleration();
  imu.linear_acceleration(toMsg(Vec3{a.x() + n.accel.x, a.y() + n.accel.y, a.z() + n.accel.z}));
  const auto diagonal = [](double std) {
    const double var = std * std;
    return std::array<double, 9>{var, 0, 0, 0, var, 0, 0, 0, var};
  };
  imu.orientation_covariance(diagonal(degToRad(o.imu_orientation_std_deg)));
  imu.angular_velocity_covariance(diagonal(degToRad(o.imu_gyro_std_dps)));
  imu.linear_acceleration_covariance(diagonal(o.imu_accel_std_mps2));
}

}  // namespace asvsim::ros2
