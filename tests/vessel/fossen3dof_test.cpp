// Physics tests of the fossen3dof model and its `otter` parameter set.

#include "asvsim/vessel/fossen3dof.hpp"
#include "asvsim/vessel/fossen3dof_matrices.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "asvsim/core/units.hpp"
#include "asvsim/vessel/vessel.hpp"

namespace asvsim {
namespace {

double radps(double rpm) { return rpm * kPi / 30.0; }

Eigen::Vector3d vec(const BodyVelocity& nu) { return {nu.u, nu.v, nu.r}; }

BodyVelocity randomVelocity(std::mt19937& rng) {
  std::uniform_real_distribution<double> lin(-3.0, 3.0), ang(-1.5, 1.5);
  return {lin(rng), lin(rng), ang(rng)};
}

double kineticEnergy(const Fossen3DofParams& p, const BodyVelocity& nu) {
  const Eigen::Vector3d x = vec(nu);
  return 0.5 * x.dot(fossen3dofMassMatrix(p) * x);
}

BodyVelocity rk4Step(const Fossen3DofParams& p, const BodyVelocity& nu, const ActuatorState& act, double dt) {
  auto f = [&](const BodyVelocity& x) { return fossen3dofAccelerations(p, x, act); };
  auto add = [](const BodyVelocity& a, const BodyVelocity& d, double h) {
    return BodyVelocity{a.u + h * d.u, a.v + h * d.v, a.r + h * d.r};
  };
  const BodyVelocity k1 = f(nu);
  const BodyVelocity k2 = f(add(nu, k1, 0.5 * dt));
  const BodyVelocity k3 = f(add(nu, k2, 0.5 * dt));
  const BodyVelocity k4 = f(add(nu, k3, dt));
  return {nu.u + dt / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u),
          nu.v + dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v),
          nu.r + dt / 6.0 * (k1.r + 2.0 * k2.r + 2.0 * k3.r + k4.r)};
}

// ---- the otter parameter set, re-derived here from otter.py's published numbers ----

TEST(Fossen3DofOtter, DefaultsAreOtterPyReducedTo3Dof) {
  const Fossen3DofParams p{};
  const double g = 9.81, m = 55.0, mp = 25.0, L = 2.0;
  const double xg = (m * 0.2 + mp * 0.05) / (m + mp);
  // otter.py Ig[2,2] (hull about the corrected CG plus the payload), then MRB[5,5] = Ig_zz + (m+mp) xg^2
  const double Igz = m * std::pow(0.25 * L, 2) + m * xg * xg + mp * 0.05 * 0.05;
  const double Iz = Igz + (m + mp) * xg * xg;

  EXPECT_DOUBLE_EQ(p.mass_kg, 80.0);
  EXPECT_DOUBLE_EQ(p.xg_m, 0.153125);
  EXPECT_NEAR(p.Iz_kgm2, Iz, 1e-12);
  EXPECT_DOUBLE_EQ(p.Xudot, 5.5);
  EXPECT_DOUBLE_EQ(p.Yvdot, 82.5);
  EXPECT_NEAR(p.Nrdot, 1.7 * Igz, 1e-12);

  const Eigen::Matrix3d M = fossen3dofMassMatrix(p);
  EXPECT_DOUBLE_EQ(M(0, 0), 85.5);
  EXPECT_DOUBLE_EQ(M(1, 1), 162.5);
  EXPECT_DOUBLE_EQ(M(1, 2), 12.25);
  EXPECT_NEAR(M(2, 2), 42.651450, 1e-6);
  EXPECT_DOUBLE_EQ(M(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(M(0, 2), 0.0);

  // damping from Umax and the time constants (T_sway = T_yaw = 1 s)
  EXPECT_NEAR(p.Xu, 24.4 * g / (6 * 0.5144), 1e-12);
  EXPECT_NEAR(p.Yv, M(1, 1) / 1.0, 1e-12);
  EXPECT_NEAR(p.Nr, M(2, 2) / 1.0, 1e-12);
  EXPECT_NEAR(p.Nrr, 10.0 * M(2, 2), 1e-12);

  const double draft = (m + mp) / 1025.0 / (2 * 0.4 * 0.25 * L);
  EXPECT_NEAR(p.draft_m, draft, 1e-15);
  EXPECT_DOUBLE_EQ(p.length_m, 2.0);
  // B/2T = 0.6406 lies between Hoerner's points (0.5585, 1.0836) and (0.6464, 0.9986)
  const double x = 0.25 / (2 * draft);
  EXPECT_NEAR(p.Cd_2d, 1.0836 + (x - 0.5585) * (0.9986 - 1.0836) / (0.6464 - 0.5585), 1e-12);
  EXPECT_NEAR(p.Cd_2d, 1.00418, 1e-5);

  EXPECT_DOUBLE_EQ(p.k_pos, 0.01108);
  EXPECT_DOUBLE_EQ(p.k_neg, 0.006445);
  EXPECT_DOUBLE_EQ(p.prop_y_m, 0.395);
  EXPECT_DOUBLE_EQ(p.Yd, 0.0);
  EXPECT_DOUBLE_EQ(p.Nd, 0.0);

  // rpm limits from otter.py n_max / n_min
  EXPECT_NEAR(kOtterRpmMax, std::sqrt(0.5 * 24.4 * g / p.k_pos) * 30.0 / kPi, 1e-9);
  EXPECT_NEAR(kOtterRpmMin, -std::sqrt(0.5 * 13.6 * g / p.k_neg) * 30.0 / kPi, 1e-9);
  EXPECT_NEAR(kOtterRpmMax, 992.467, 1e-3);
  EXPECT_NEAR(kOtterRpmMin, -971.514, 1e-3);

  const Fossen3DofParams q = otterParams();
  EXPECT_EQ(fossen3dofMassMatrix(q), M);
}

TEST(Fossen3DofOtter, HoernerCoefficientInterpolatesAndClamps) {
  EXPECT_DOUBLE_EQ(hoernerCrossFlowCd(2 * 0.5585, 1.0), 1.0836);  // a table point
  EXPECT_DOUBLE_EQ(hoernerCrossFlowCd(0.001, 1.0), 1.9661);       // below the table
  EXPECT_DOUBLE_EQ(hoernerCrossFlowCd(100.0, 1.0), 0.5593);       // above the table
  EXPECT_NEAR(hoernerCrossFlowCd(2 * 0.5, 1.0), 1.2108 + (0.5 - 0.4933) * (1.0836 - 1.2108) / (0.5585 - 0.4933), 1e-12);
}

// ---- steady states ----

TEST(Fossen3Dof, SteadySurgeSpeedBalancesThrustAndLinearDrag) {
  // at v = r = 0 the Coriolis and cross-flow terms vanish: 2 k_pos n^2 = Xu u
  const Fossen3DofParams p{};
  const DynamicsParams dp = p;
  for (double rpm : {50.0, 200.0, 500.0, 707.0, 800.0, 950.0}) {
    const double n = radps(rpm);
    const double expected = 2.0 * p.k_pos * n * n / p.Xu;
    EXPECT_NEAR(steadySurgeSpeed(dp, rpm), expected, 1e-6 * expected) << rpm << " rpm";
  }
  EXPECT_NEAR(steadySurgeSpeed(dp, 500.0), 0.783358, 1e-6);
  EXPECT_NEAR(steadySurgeSpeed(dp, 800.0), 2.005397, 1e-6);
  // otter.py sets Xu so that full forward bollard pull holds the boat at Umax = 6 kn
  EXPECT_NEAR(steadySurgeSpeed(dp, kOtterRpmMax), 6 * 0.5144, 1e-9);
}

TEST(Fossen3Dof, ReverseThrustUsesKNeg) {
  const Fossen3DofParams p{};
  const double n = radps(600.0);
  EXPECT_DOUBLE_EQ(fossen3dofPropellerThrust(p, 600.0), p.k_pos * n * n);
  EXPECT_DOUBLE_EQ(fossen3dofPropellerThrust(p, -600.0), -p.k_neg * n * n);
  EXPECT_DOUBLE_EQ(fossen3dofPropellerThrust(p, 0.0), 0.0);

  // from rest both propellers astern: surge deceleration is 2 k_neg n^2 / (m + Xudot)
  const BodyVelocity a = fossen3dofAccelerations(p, {}, {0.0, -600.0, -600.0});
  EXPECT_NEAR(a.u, -2.0 * p.k_neg * n * n / (p.mass_kg + p.Xudot), 1e-12);
  EXPECT_DOUBLE_EQ(a.v, 0.0);
  EXPECT_DOUBLE_EQ(a.r, 0.0);

  const double expected = -2.0 * p.k_neg * n * n / p.Xu;
  EXPECT_NEAR(steadySurgeSpeed(DynamicsParams{p}, -600.0), expected, 1e-6 * std::abs(expected));
  // and astern is weaker than ahead by k_neg / k_pos
  EXPECT_NEAR(-steadySurgeSpeed(DynamicsParams{p}, -600.0) / steadySurgeSpeed(DynamicsParams{p}, 600.0),
              p.k_neg / p.k_pos, 1e-6);
}

// ---- structure of the matrices ----

TEST(Fossen3Dof, MassMatrixIsSymmetricPositiveDefinite) {
  const Eigen::Matrix3d M = fossen3dofMassMatrix(Fossen3DofParams{});
  EXPECT_EQ(M, M.transpose());
  Eigen::LLT<Eigen::Matrix3d> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
  const Eigen::Vector3d eig = M.selfadjointView<Eigen::Lower>().eigenvalues();
  EXPECT_GT(eig.minCoeff(), 0.0);
}

TEST(Fossen3Dof, CoriolisIsSkewSymmetricAndDoesNoWork) {
  const Fossen3DofParams p{};
  std::mt19937 rng(12345);
  for (int i = 0; i < 200; ++i) {
    const BodyVelocity nu = randomVelocity(rng);
    const Eigen::Matrix3d C = fossen3dofCoriolis(p, nu);
    EXPECT_LT((C + C.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::Vector3d x = vec(nu);
    EXPECT_NEAR(x.dot(C * x), 0.0, 1e-9);
  }
  // and it is not trivially zero: the sway-yaw centripetal force m u r appears
  const Eigen::Matrix3d C = fossen3dofCoriolis(p, {1.0, 0.0, 0.5});
  EXPECT_NEAR((C * Eigen::Vector3d(1.0, 0.0, 0.5)).y(), (p.mass_kg + p.Xudot) * 0.5, 1e-12);
}

TEST(Fossen3Dof, LinearDampingIsDiagonalPositive) {
  const Fossen3DofParams p{};
  const Eigen::Matrix3d D = fossen3dofLinearDamping(p);
  EXPECT_EQ(D, Eigen::Vector3d(p.Xu, p.Yv, p.Nr).asDiagonal().toDenseMatrix());
  EXPECT_GT(D.diagonal().minCoeff(), 0.0);
}

TEST(Fossen3Dof, AccelerationsSolveTheMatrixEquation) {
  // M nu_dot + C nu + D nu + [0, 0, Nrr |r| r] - tau_crossflow = tau, for random states and inputs
  Fossen3DofParams p{};
  p.Yd = -20.0;
  p.Nd = 20.0;
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> rpm(-900.0, 900.0), rud(-0.5, 0.5);
  const Eigen::Matrix3d M = fossen3dofMassMatrix(p);
  const Eigen::Matrix3d D = fossen3dofLinearDamping(p);
  for (int i = 0; i < 200; ++i) {
    const BodyVelocity nu = randomVelocity(rng);
    const ActuatorState act{rud(rng), rpm(rng), rpm(rng)};
    const Eigen::Vector3d x = vec(nu);
    const Eigen::Vector3d lhs = M * vec(fossen3dofAccelerations(p, nu, act)) + fossen3dofCoriolis(p, nu) * x + D * x +
                                Eigen::Vector3d(0.0, 0.0, p.Nrr * std::abs(nu.r) * nu.r) -
                                fossen3dofCrossFlowDrag(p, nu);
    const Eigen::Vector3d tau = fossen3dofControlForces(p, nu, act);
    EXPECT_LT((lhs - tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau.cwiseAbs().maxCoeff())) << i;
  }
}

TEST(Fossen3Dof, CrossFlowDragStripSums) {
  const Fossen3DofParams p{};
  const double dx = p.length_m / 20.0;
  const double k = 0.5 * p.rho_kgm3 * p.draft_m * p.Cd_2d * dx;
  // pure sway: every one of the 21 stations sees v; the moment cancels fore and aft
  const Eigen::Vector3d s = fossen3dofCrossFlowDrag(p, {0.0, 0.8, 0.0});
  EXPECT_NEAR(s.y(), -k * 21.0 * 0.8 * 0.8, 1e-12);
  EXPECT_NEAR(s.z(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.x(), 0.0);
  // pure yaw: no net side force, a moment -k r|r| sum |x_i|^3 opposing r
  const double r = -0.6;
  double sum = 0.0;
  for (int i = 0; i <= 20; ++i) sum += std::pow(std::abs(-1.0 + i * dx), 3);
  const Eigen::Vector3d y = fossen3dofCrossFlowDrag(p, {1.0, 0.0, r});
  EXPECT_NEAR(y.y(), 0.0, 1e-12);
  EXPECT_NEAR(y.z(), -k * r * std::abs(r) * sum, 1e-12);
  EXPECT_GT(y.z(), 0.0);
}

// ---- sign conventions ----

TEST(Fossen3Dof, StrongerLeftPropellerTurnsToStarboard) {
  const Fossen3DofParams p{};
  // from rest and when running ahead at steady speed
  for (double u0 : {0.0, steadySurgeSpeed(DynamicsParams{p}, 600.0)}) {
    const BodyVelocity nu{u0, 0.0, 0.0};
    EXPECT_GT(fossen3dofAccelerations(p, nu, {0.0, 700.0, 500.0}).r, 0.0) << u0;
    EXPECT_LT(fossen3dofAccelerations(p, nu, {0.0, 500.0, 700.0}).r, 0.0) << u0;
    EXPECT_DOUBLE_EQ(fossen3dofAccelerations(p, nu, {0.0, 600.0, 600.0}).r, 0.0) << u0;
  }
  // N = prop_y (T_L - T_R)
  const Eigen::Vector3d tau = fossen3dofControlForces(p, {}, {0.0, 700.0, 500.0});
  EXPECT_NEAR(tau.z(), p.prop_y_m * (p.k_pos * std::pow(radps(700.0), 2) - p.k_pos * std::pow(radps(500.0), 2)), 1e-12);
  EXPECT_GT(tau.z(), 0.0);

  // the turn settles at a positive yaw rate (RK4, 10 ms, 60 s)
  BodyVelocity nu{};
  for (int i = 0; i < 6000; ++i) nu = rk4Step(p, nu, {0.0, 700.0, 500.0}, 0.01);
  EXPECT_GT(nu.r, 0.0);
  EXPECT_GT(nu.u, 0.0);
  EXPECT_LT(std::abs(fossen3dofAccelerations(p, nu, {0.0, 700.0, 500.0}).r), 1e-6);
}

TEST(Fossen3Dof, PositiveRudderTurnsToStarboard) {
  Fossen3DofParams p{};
  p.Nd = 25.0;  // Nd > 0: delta > 0 gives N > 0
  const ActuatorState act{0.3, 0.0, 0.0};
  EXPECT_GT(fossen3dofAccelerations(p, {1.5, 0.0, 0.0}, act).r, 0.0);
  EXPECT_LT(fossen3dofAccelerations(p, {1.5, 0.0, 0.0}, {-0.3, 0.0, 0.0}).r, 0.0);
  // a rudder aft of the origin also pushes the stern to port: Y = -N / 1 m
  p.Yd = -25.0;
  EXPECT_GT(fossen3dofAccelerations(p, {1.5, 0.0, 0.0}, act).r, 0.0);
  // the rudder force goes as u|u|
  const Eigen::Vector3d tau = fossen3dofControlForces(p, {-2.0, 0.0, 0.0}, act);
  EXPECT_NEAR(tau.z(), p.Nd * -4.0 * 0.3, 1e-12);
  EXPECT_NEAR(tau.y(), p.Yd * -4.0 * 0.3, 1e-12);
  // the otter set has no rudder
  EXPECT_DOUBLE_EQ(fossen3dofAccelerations(Fossen3DofParams{}, {1.5, 0.0, 0.0}, act).r, 0.0);
}

// ---- dissipation ----

TEST(Fossen3Dof, UnforcedMotionLosesEnergy) {
  // dE/dt = nu^T M nu_dot = nu^T (-C nu - D(nu) nu) < 0 for nu != 0 with tau = 0
  const Fossen3DofParams p{};
  const Eigen::Matrix3d M = fossen3dofMassMatrix(p);
  std::mt19937 rng(4242);
  for (int i = 0; i < 500; ++i) {
    const BodyVelocity nu = randomVelocity(rng);
    const double dEdt = vec(nu).dot(M * vec(fossen3dofAccelerations(p, nu, {})));
    // at least the linear damping's share: nu^T D nu
    const double linear = vec(nu).dot(fossen3dofLinearDamping(p) * vec(nu));
    EXPECT_LE(dEdt, -linear + 1e-9) << i;
  }
}

TEST(Fossen3Dof, PureSwayAndYawDecay) {
  const Fossen3DofParams p{};
  for (const BodyVelocity start : {BodyVelocity{0.0, 1.0, 0.0}, BodyVelocity{0.0, -0.7, 0.0},
                                   BodyVelocity{0.0, 0.0, 0.8}, BodyVelocity{0.0, 0.0, -1.2}}) {
    BodyVelocity nu = start;
    double e = kineticEnergy(p, nu);
    const double e0 = e;
    for (int i = 0; i < 1000; ++i) {  // 10 s at 10 ms
      nu = rk4Step(p, nu, {}, 0.01);
      const double e_next = kineticEnergy(p, nu);
      ASSERT_LT(e_next, e) << "step " << i;
      e = e_next;
    }
    // time constants of about 1 s: after 10 s almost nothing is left
    EXPECT_LT(e, 1e-6 * e0);
    // the sway-yaw motion couples into surge only through C(nu) nu, and everything dies out
    EXPECT_LT(vec(nu).norm(), 1e-3 * vec(start).norm());
  }
}

TEST(Fossen3Dof, DispatchThroughVesselInterface) {
  const DynamicsParams dp = Fossen3DofParams{};
  EXPECT_STREQ(modelName(dp), "fossen3dof");
  const BodyVelocity nu{1.0, 0.2, -0.1};
  const ActuatorState act{0.0, 400.0, 300.0};
  const BodyVelocity a = accelerations(dp, nu, act);
  const BodyVelocity b = fossen3dofAccelerations(Fossen3DofParams{}, nu, act);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.r, b.r);
}

}  // namespace
}  // namespace asvsim
