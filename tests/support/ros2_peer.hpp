#pragma once
// The ROS 2 cross-vendor tests' processes (tests/ros2): `asvsim serve --ros2`
// (Fast DDS) and the Cyclone DDS peer (tests/ros2/peer, ASVSIM_ROS2_PEER),
// each optionally under strace for the loopback proof
// (support/socket_inspector.hpp). The peer's stdout is one JSON object a line:
// samples ("topic", "recv_ns", "source_ns", "data") and, at its end, one
// "summary" per reader and writer.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "support/process_support.hpp"
#include "support/socket_inspector.hpp"

namespace asvsim::testing {

/// A DDS domain of this test process's own, in 20..99: tests run in parallel
/// as separate processes; each takes the first domain, from its pid on,
/// whose lock file (TMP/asvsim_ros2_domain_D.lock, flock) no other process
/// holds, and holds it until it exits. Other ROS 2 tests of this repository
/// use 100..199.
inline int ownDomainId() {
  static const int domain = [] {
    constexpr int kFirst = 20, kCount = 80;
    for (int i = 0; i < kCount; ++i) {
      const int d = kFirst + static_cast<int>((::getpid() + i) % kCount);
      const fs::path lock = fs::temp_directory_path() / ("asvsim_ros2_domain_" + std::to_string(d) + ".lock");
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
      if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock lives with the process
      if (fd >= 0) ::close(fd);
    }
    throw std::runtime_error("no free DDS domain in 20..99 for this test");
  }();
  return domain;
}

/// The ROS 2 type names (pkg::msg::dds_::Type_) the tests use.
namespace ros2type {
inline const char* kClock = "rosgraph_msgs::msg::dds_::Clock_";
inline const char* kOdometry = "nav_msgs::msg::dds_::Odometry_";
inline const char* kLaserScan = "sensor_msgs::msg::dds_::LaserScan_";
inline const char* kNavSatFix = "sensor_msgs::msg::dds_::NavSatFix_";
inline const char* kImu = "sensor_msgs::msg::dds_::Imu_";
inline const char* kFloat64 = "std_msgs::msg::dds_::Float64_";
inline const char* kUInt32 = "std_msgs::msg::dds_::UInt32_";
inline const char* kTwist = "geometry_msgs::msg::dds_::Twist_";
inline const char* kTf = "tf2_msgs::msg::dds_::TFMessage_";
inline const char* kPath = "nav_msgs::msg::dds_::Path_";
inline const char* kPoseStamped = "geometry_msgs::msg::dds_::PoseStamped_";
inline const char* kString = "std_msgs::msg::dds_::String_";
}  // namespace ros2type

/// A program run with its stdout and stderr in files of `dir` (NAME.out,
/// NAME.err), under `strace -f` (NAME.strace) when `traced`.
class TracedProgram {
 public:
  TracedProgram(const fs::path& dir, const std::string& name, std::vector<std::string> argv, bool traced)
      : out_(dir / (name + ".out")), err_(dir / (name + ".err")), trace_(dir / (name + ".strace")), traced_(traced) {
    if (traced)
      argv.insert(argv.begin(), {"strace", "-f", "-qq", "-s", "0", "-e",
                                 std::string("trace=") + kNetworkTraceSyscalls, "-o", trace_.string()});
    const fs::path out = out_, err = err_;
    process_ = std::make_unique<Process>([argv, out, err]() mutable {
      if (FILE* f = std::freopen(out.c_str(), "w", stdout)) (void)f;
      if (FILE* f = std::freopen(err.c_str(), "w", stderr)) (void)f;
      std::vector<char*> args;
      for (std::string& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      ::execvp(args[0], args.data());
      return 127;
    });
  }
  Process& process() { return *process_; }
  /// The traced program's own pid (strace's child when traced), or -1 while
  /// it has not started.
  pid_t programPid() const {
    if (!traced_) return process_->pid();
    const std::vector<pid_t> c = childPids(process_->pid());
    return c.empty() ? -1 : c.front();
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }
  std::string trace() const { return slurp(trace_); }

 private:
  fs::path out_, err_, trace_;
  bool traced_;
  std::unique_ptr<Process> process_;
};

/// The peer's output lines parsed: samples by topic and the end summaries.
struct PeerOutput {
  std::vector<nlohmann::json> samples;
  std::vector<nlohmann::json> summaries;
  std::vector<nlohmann::json> on(const std::string& topic) const {
    std::vector<nlohmann::json> v;
    for (const auto& s : samples)
      if (s["topic"] == topic) v.push_back(s);
    return v;
  }
  /// The summary of the reader or writer ("reader"/"writer") of a topic; null if none.
  nlohmann::json summary(const std::string& kind, const std::string& topic) const {
    for (const auto& s : summaries)
      if (s["summary"] == kind && s["topic"] == topic) return s;
    return nullptr;
  }
};

inline PeerOutput parsePeerOutput(const std::string& text) {
  PeerOutput o;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    (j.contains("summary") ? o.summaries : o.samples).push_back(j);
  }
  return o;
}

/// A number of the peer's JSON ("nan", "inf", "-inf" are strings there).
inline double jsonNumber(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  const std::string s = v.get<std::string>();
  if (s == "nan") return std::nan("");
  return s == "inf" ? HUGE_VAL : -HUGE_VAL;
}

/// The Cyclone DDS peer with `args` (always with a --time-limit of its own).
inline std::vector<std::string> peerArgv(int domain, double time_limit_s, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ASVSIM_ROS2_PEER, "--domain", std::to_string(domain), "--time-limit",
                                   std::to_string(time_limit_s)};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

/// `asvsim serve SCENARIO --ros2 --ros-domain-id D --run-dir DIR/run ARGS`.
inline std::vector<std::string> serveRos2Argv(const fs::path& scenario, const fs::path& dir, int domain,
                                              const std::vector<std::string>& args) {
  std::vector<std::string> argv = {ASVSIM_CLI,       "serve", scenario.string(), "--ros2", "--ros-domain-id",
                                   std::to_string(domain), "--run-dir", (dir / "run").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

}  // namespace asvsim::testing
