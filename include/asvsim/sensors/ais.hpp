#pragma once
/// \file
/// AIS receiver (docs/sensors.md): the traffic boats' position reports as a
/// receiver on the vessel gets them. Each boat transmits every interval_s,
/// boat slot k at the phase frac(k phi) interval_s (phi the golden ratio's
/// fractional part, so the reports of many boats spread over the interval
/// without a random stream); a report is received when the boat lies within
/// range_m. A report carries what AIS message 1 and message 5 carry (ITU-R
/// M.1371-5): the MMSI (247990000 + slot, as the NMEA adapter's), the
/// position at the report, COG in 0.1 deg and SOG in 0.1 kn (the message's
/// resolutions), and the hull's length and beam. The receiver keeps the
/// latest report of each MMSI and forgets a target not heard for lost_after_s.
///
/// The table is a plain value in the sensor suite's state; a navigation in
/// another process rebuilds the same table from the reports (the service's
/// `ais` topic) with applyAisReport and forgetLostAisTargets.

#include <cstdint>
#include <vector>

#include "asvsim/core/time.hpp"
#include "asvsim/sensors/pose.hpp"
#include "asvsim/world/world.hpp"

namespace asvsim {

struct AisParams {
  double interval_s = 2.0;      ///< reporting interval of every boat [s] (Class A at 14-23 kn: 6 s; turning: 2 s)
  double range_m = 9260.0;      ///< reception range [m] (5 nmi, VHF between small craft)
  double lost_after_s = 20.0;   ///< a target not heard for this long is dropped [s]
};

/// The MMSI of the boat in world slot k is kAisMmsiBase + k.
inline constexpr std::uint32_t kAisMmsiBase = 247990000u;

/// One target: its latest report.
struct AisTarget {
  std::uint32_t mmsi = 0;
  SimTimeNs stamp_ns = 0;   ///< when the report was sent [ns]
  double x_m = 0.0;         ///< position at stamp_ns, north [m]
  double y_m = 0.0;         ///< position at stamp_ns, east [m]
  double cog_rad = 0.0;     ///< course over ground, [0, 2 pi), 0.1 deg steps [rad]
  double sog_mps = 0.0;     ///< speed over ground, 0.1 kn steps [m/s]
  double length_m = 0.0;    ///< hull length (message 5) [m]
  double width_m = 0.0;     ///< hull beam (message 5) [m]
};

/// The receiver's table and schedule.
struct AisReceiverState {
  std::vector<AisTarget> targets;  ///< the latest report of each MMSI heard, in MMSI order
  SimTimeNs last_ns = -1;          ///< the previous update's time (reports in (last_ns, now] are due)
  std::uint64_t reports = 0;       ///< reports received
};

/// Receives every report due in (s.last_ns, now_ns] from the boats of
/// `world` within range of `own`, then forgets the lost targets. With
/// `received`, the reports are also appended there (for the outputs).
void stepAis(const AisParams& p, AisReceiverState& s, const World& world, const VesselPose& own, SimTimeNs now_ns,
             std::vector<AisTarget>* received = nullptr);

/// Puts a report in the table (replacing the MMSI's older one).
void applyAisReport(std::vector<AisTarget>& targets, const AisTarget& report);
/// Drops the targets whose latest report is older than lost_after_s at now_ns.
void forgetLostAisTargets(const AisParams& p, std::vector<AisTarget>& targets, SimTimeNs now_ns);

/// The report boat `id` sends now (quantised as on the air).
AisTarget aisReportOf(const Boat& boat, BoatId id, SimTimeNs now_ns);

}  // namespace asvsim
