#pragma once
/// \file
/// Georeference: the world frame is a local tangent plane, NED (x north, y east,
/// z down), with its origin at the scenario's reference point. Conversions to
/// and from WGS84 latitude/longitude go through GeographicLib's LocalCartesian
/// (exact on the ellipsoid, not a flat-earth approximation).

#include <memory>

namespace asvsim {

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct PointNed {
  double x_m = 0.0;  ///< north [m]
  double y_m = 0.0;  ///< east [m]
};

class Georef {
 public:
  explicit Georef(LatLon origin = {});
  Georef(const Georef& other);
  Georef& operator=(const Georef& other);
  Georef(Georef&&) noexcept;
  Georef& operator=(Georef&&) noexcept;
  ~Georef();

  const LatLon& origin() const { return origin_; }
  PointNed toNed(const LatLon& p) const;
  LatLon toLatLon(const PointNed& p) const;

 private:
  struct Impl;
  LatLon origin_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asvsim
