#include "asvsim/vessel/fossen3dof.hpp"
#include "asvsim/vessel/fossen3dof_matrices.hpp"

#include "asvsim/vessel/loads.hpp"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>

namespace asvsim {

namespace {

constexpr double kRadPerSecPerRpm = std::numbers::pi / 30.0;
// strips in the cross-flow integral, as otter.py / gnc.py crossFlowDrag (n = 20, n + 1 stations)
constexpr int kCrossFlowStrips = 20;

struct CrossFlow {
  double Y;  // sway force [N]
  double N;  // yaw moment [N m]
};

using StationArray = Eigen::Array<double, kCrossFlowStrips + 1, 1>;

// station positions x_i / L = -1/2 + i/20, i = 0..20
alignas(16) constexpr std::array<double, kCrossFlowStrips + 1> kStations = [] {
  std::array<double, kCrossFlowStrips + 1> xi{};
  for (int i = 0; i <= kCrossFlowStrips; ++i) xi[i] = -0.5 + static_cast<double>(i) / kCrossFlowStrips;
  return xi;
}();

CrossFlow crossFlow(const Fossen3DofParams& p, double v, double r) {
  // gnc.py sums 21 stations from -L/2 to L/2, each weighted dx = L/20; kept as published.
  // fixed-size Eigen arrays: no allocation, and the sums run in SIMD packets
  const Eigen::Map<const StationArray> xi(kStations.data());
  const StationArray w = v + (p.length_m * r) * xi;  // local cross-flow velocity of each strip
  const StationArray q = w.abs() * w;
  const double dx = p.length_m / kCrossFlowStrips;
  const double k = 0.5 * p.rho_kgm3 * p.draft_m * p.Cd_2d * dx;
  return {-k * q.sum(), -k * p.length_m * (xi * q).sum()};
}

}  // namespace

Fossen3DofParams otterParams() { return Fossen3DofParams{}; }

Eigen::Matrix3d fossen3dofMassMatrix(const Fossen3DofParams& p) {
  const double mxg = p.mass_kg * p.xg_m;
  Eigen::Matrix3d M;
  M << p.mass_kg + p.Xudot, 0.0, 0.0,
       0.0, p.mass_kg + p.Yvdot, mxg,
       0.0, mxg, p.Iz_kgm2 + p.Nrdot;
  return M;
}

Eigen::Matrix3d fossen3dofCoriolis(const Fossen3DofParams& p, const BodyVelocity& nu_r) {
  const double m = p.mass_kg;
  const double u = nu_r.u, v = nu_r.v, r = nu_r.r;
  Eigen::Matrix3d C_rb;
  C_rb << 0.0, -m * r, -m * p.xg_m * r,
          m * r, 0.0, 0.0,
          m * p.xg_m * r, 0.0, 0.0;
  Eigen::Matrix3d C_a;
  C_a << 0.0, 0.0, -p.Yvdot * v,
         0.0, 0.0, p.Xudot * u,
         p.Yvdot * v, -p.Xudot * u, 0.0;
  return C_rb + C_a;
}

Eigen::Matrix3d fossen3dofLinearDamping(const Fossen3DofParams& p) {
  return Eigen::Vector3d(p.Xu, p.Yv, p.Nr).asDiagonal();
}

Eigen::Vector3d fossen3dofCrossFlowDrag(const Fossen3DofParams& p, const BodyVelocity& nu_r) {
  const CrossFlow cf = crossFlow(p, nu_r.v, nu_r.r);
  return {0.0, cf.Y, cf.N};
}

double fossen3dofPropellerThrust(const Fossen3DofParams& p, double n_rpm) {
  const double n = n_rpm * kRadPerSecPerRpm;
  return (n > 0.0 ? p.k_pos : p.k_neg) * n * std::abs(n);
}

Eigen::Vector3d fossen3dofControlForces(const Fossen3DofParams& p, const BodyVelocity& nu_r, const ActuatorState& act) {
  const double tL = fossen3dofPropellerThrust(p, act.nL_rpm);
  const double tR = fossen3dofPropellerThrust(p, act.nR_rpm);
  const double rudder = nu_r.u * std::abs(nu_r.u) * act.rudder_rad;
  // left propeller at y = -prop_y: N = -y F_x sums to prop_y (T_L - T_R)
  return {tL + tR, p.Yd * rudder, p.prop_y_m * (tL - tR) + p.Nd * rudder};
}

BodyVelocity fossen3dofAccelerations(const Fossen3DofParams& p, const BodyVelocity& nu_r, const ActuatorState& act,
                                     const BodyForce* tau_ext) {
  // plain arithmetic on the matrices documented in the header: this runs four times per
  // physics step, so no Eigen temporaries and no general 3x3 inverse
  const double u = nu_r.u, v = nu_r.v, r = nu_r.r;
  const double m = p.mass_kg;
  const double mxg = m * p.xg_m;

  const Eigen::Vector3d tau = fossen3dofControlForces(p, nu_r, act);
  const CrossFlow cf = crossFlow(p, v, r);

  // C(nu) nu with C = C_RB + C_A
  const double c_x = -(m + p.Yvdot) * v * r - mxg * r * r;
  const double c_y = (m + p.Xudot) * u * r;
  const double c_n = mxg * u * r + (p.Yvdot - p.Xudot) * u * v;

  double f_x = tau.x() - c_x - p.Xu * u;
  double f_y = tau.y() - c_y - p.Yv * v + cf.Y;
  double f_n = tau.z() - c_n - p.Nr * r - p.Nrr * std::abs(r) * r + cf.N;
  // only when there are loads: adding a zero could turn a -0 into +0 and change the golden hashes
  if (tau_ext) {
    f_x += tau_ext->X_n;
    f_y += tau_ext->Y_n;
    f_n += tau_ext->N_nm;
  }

  // M is block diagonal: surge alone, sway-yaw 2x2 (Cramer's rule)
  const double m11 = m + p.Xudot;
  const double m22 = m + p.Yvdot;
  const double m33 = p.Iz_kgm2 + p.Nrdot;
  const double det = m22 * m33 - mxg * mxg;
  return {f_x / m11, (m33 * f_y - mxg * f_n) / det, (m22 * f_n - mxg * f_y) / det};
}

}  // namespace asvsim
