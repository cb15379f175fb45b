#include "asvsim/sensors/nav_sensors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "asvsim/core/units.hpp"

namespace asvsim {

namespace {
double noise(Rng* rng, double std_dev, const char* who) {
  if (std_dev <= 0.0) return 0.0;
  if (rng == nullptr) throw std::invalid_argument(std::string(who) + ": noise needs an Rng");
  return rng->normal(0.0, std_dev);
}
}  // namespace

GpsFix readGps(const GpsParams& p, const Georef& georef, const VesselPose& pose, Rng* rng) {
  GpsFix f;
  const double dn = noise(rng, p.position_std_m, "readGps");
  const double de = noise(rng, p.position_std_m, "readGps");
  f.position = georef.toLatLon({pose.x_m + dn, pose.y_m + de});
  f.sog_mps = std::max(0.0, std::hypot(pose.vn_mps, pose.ve_mps) + noise(rng, p.sog_std_mps, "readGps"));
  f.cog_rad = wrapTwoPi(courseOf(pose.vn_mps, pose.ve_mps) + noise(rng, p.cog_std_rad, "readGps"));
  return f;
}

double readCompass(const CompassParams& p, const VesselPose& pose, Rng* rng) {
  return wrapTwoPi(pose.psi_rad + noise(rng, p.heading_std_rad, "readCompass"));
}

double readDepth(const DepthSounderParams& p, const World& world, const VesselPose& pose, Rng* rng) {
  const Vec2 at{pose.x_m, pose.y_m};
  if (world.map().isLand(at)) return 0.0;
  double depth = world.map().depthAt(at);
  world.forEachShallow([&](const ShallowDef& s, ShallowId) {
    if (s.depth_m < depth && insideEllipse(at, s.ellipse())) depth = s.depth_m;
  });
  const double reading = depth - p.transducer_depth_m + noise(rng, p.std_m, "readDepth");
  return std::clamp(reading, 0.0, p.max_depth_m);
}

}  // namespace asvsim
