// Actuator limits and dynamics (the thesis's dynamic_motors switch).

#include <gtest/gtest.h>

#include <cmath>

#include "asvsim/core/units.hpp"
#include "asvsim/vessel/vessel.hpp"

namespace asvsim {
namespace {

TEST(Actuators, CommandsAreClampedToTheLimits) {
  ActuatorParams p;
  const ActuatorCommand c = clampCommand(p, {degToRad(45.0), 1500.0, -2000.0});
  EXPECT_DOUBLE_EQ(c.rudder_rad, degToRad(30.0));
  EXPECT_DOUBLE_EQ(c.nL_rpm, 1000.0);
  EXPECT_DOUBLE_EQ(c.nR_rpm, -1000.0);
}

TEST(Actuators, WithoutMotorDynamicsTheyFollowAtOnce) {
  ActuatorParams p;
  ActuatorState a;
  stepActuators(p, {0.2, 600.0, 400.0}, 0.01, a);
  EXPECT_DOUBLE_EQ(a.rudder_rad, 0.2);
  EXPECT_DOUBLE_EQ(a.nL_rpm, 600.0);
  EXPECT_DOUBLE_EQ(a.nR_rpm, 400.0);
}

TEST(Actuators, RpmLagIsFirstOrderWithItsTimeConstant) {
  ActuatorParams p;
  p.dynamic = true;
  p.rpm_time_constant_s = 0.5;
  ActuatorState a;
  const double dt = 0.01;
  for (int i = 0; i < 50; ++i) stepActuators(p, {0.0, 800.0, -800.0}, dt, a);
  // after one time constant: 1 - e^-1 of the step, exactly (exact discretisation)
  EXPECT_NEAR(a.nL_rpm, 800.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(a.nR_rpm, -800.0 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(Actuators, RudderSlewsAtItsRateLimit) {
  ActuatorParams p;
  p.dynamic = true;
  p.rudder_rate_radps = degToRad(20.0);
  ActuatorState a;
  for (int i = 0; i < 50; ++i) stepActuators(p, {degToRad(30.0), 0.0, 0.0}, 0.01, a);
  EXPECT_NEAR(a.rudder_rad, degToRad(10.0), 1e-12);  // 0.5 s at 20 deg/s
  for (int i = 0; i < 200; ++i) stepActuators(p, {degToRad(30.0), 0.0, 0.0}, 0.01, a);
  EXPECT_NEAR(a.rudder_rad, degToRad(30.0), 1e-12);  // and stops at the command
}

}  // namespace
}  // namespace asvsim
