#include "asvsim/geo/georef.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace asvsim {

struct Georef::Impl {
  GeographicLib::LocalCartesian frame;
};

Georef::Georef(LatLon origin)
    : origin_(origin), impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, 0.0)})) {}
Georef::Georef(const Georef& other) : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
Georef& Georef::operator=(const Georef& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}
Georef::Georef(Georef&&) noexcept = default;
Georef& Georef::operator=(Georef&&) noexcept = default;
Georef::~Georef() = default;

PointNed Georef::toNed(const LatLon& p) const {
  double east = 0, north = 0, up = 0;
  impl_->frame.Forward(p.lat_deg, p.lon_deg, 0.0, east, north, up);
  return {north, east};
}

LatLon Georef::toLatLon(const PointNed& p) const {
  double lat = 0, lon = 0, h = 0;
  // the world frame lies on the tangent plane; points are on it (up = 0)
  impl_->frame.Reverse(p.y_m, p.x_m, 0.0, lat, lon, h);
  return {lat, lon};
}

}  // namespace asvsim
