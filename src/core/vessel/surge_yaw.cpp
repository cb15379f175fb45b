#include "asvsim/vessel/surge_yaw.hpp"

#include <cmath>

#include "asvsim/vessel/loads.hpp"

namespace asvsim {

BodyVelocity surgeYawAccelerations(const SurgeYawParams& p, const BodyVelocity& nu_r, const ActuatorState& act,
                                   const BodyForce* tau_ext) {
  const double u = nu_r.u;
  const double r = nu_r.r;
  const double au = std::abs(u);
  const double d = act.rudder_rad;
  const double tL = act.nL_rpm * std::abs(act.nL_rpm);
  const double tR = act.nR_rpm * std::abs(act.nR_rpm);

  double surge_force = p.Xu * u + p.Xuu * u * au + p.Xuuu * u * au * au + p.Xuuuu * u * au * au * au +
                             p.Knn * (tL + tR) + p.Xu2d2 * u * u * d * d;
  // the thesis's yaw equation plus the differential-thrust term (docs/models.md):
  // a stronger left propeller pushes the bow to starboard (r > 0)
  double yaw_moment = p.Krr * r + p.Kr * std::abs(r) * r + p.Kud * u * d + p.Kdiff * (tL - tR);
  if (tau_ext) {  // only then: a zero added could turn -0 into +0 (the golden hashes)
    surge_force += tau_ext->X_n;
    yaw_moment += tau_ext->N_nm;
  }
  return {surge_force / p.mass_kg, 0.0, yaw_moment / p.Iz};
}

}  // namespace asvsim
