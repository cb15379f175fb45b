// `asvsim serve SCENARIO.yaml`: owns the ScenarioRun and exposes it over
// sockets with the native protocol (docs/protocol.md). Exit codes as `run`:
// 0 success, 1 run-time failure, 2 bad input.

#include "serve.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <QCoreApplication>

#include "asvsim/io/service/service.hpp"
#include "asvsim/scenario/scenario.hpp"

namespace asvsim::cli {
namespace {

constexpr int kExitRuntime = 1;
constexpr int kExitBadInput = 2;

struct ServeArgs {
  std::string scenario;
  std::vector<std::string> listen;
  std::string clock = "realtime";
  std::string pacer = "thread";
  double speed = 1.0;
  std::string run_dir;
  double duration_s = -1.0;
  double max_wall_s = 0.0;
  bool bind_any = false;
  bool quiet = false;
  std::vector<std::string> overrides;
  std::vector<std::string> laser_listen;
  std::string nav;  ///< "" (the scenario's controller), "external" (--nav) or "internal"
  std::string nav_program;
  std::size_t nav_vessel = 0;
};

// asvsim-nav: $ASVSIM_NAV, else beside this executable, else on PATH
std::string findNavProgram(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("ASVSIM_NAV"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = self.parent_path() / "asvsim-nav";
    if (std::filesystem::exists(beside, ec)) return beside.string();
  }
  if (const char* path = std::getenv("PATH")) {
    std::string p = path;
    std::size_t start = 0;
    while (start <= p.size()) {
      const std::size_t end = std::min(p.find(':', start), p.size());
      const std::filesystem::path cand = std::filesystem::path(p.substr(start, end - start)) / "asvsim-nav";
      if (::access(cand.c_str(), X_OK) == 0) return cand.string();
      start = end + 1;
    }
  }
  return "";
}

ServeArgs g_args;

}  // namespace

CLI::App* addServeCommand(CLI::App& app) {
  CLI::App* serve = app.add_subcommand("serve", "Serve a scenario over sockets (native protocol, docs/protocol.md)");
  ServeArgs& a = g_args;
  serve->add_option("scenario", a.scenario, "Scenario file (YAML)")->required();
  serve->add_option("--listen", a.listen,
                    "Endpoint: unix:PATH or tcp:HOST:PORT (repeatable; default unix:RUN_DIR/asvsim.sock)")
      ->type_name("ENDPOINT")
      ->allow_extra_args(false);
  serve->add_option("--clock", a.clock, "realtime | fast | lockstep")
      ->check(CLI::IsMember({"realtime", "fast", "lockstep"}))
      ->capture_default_str();
  serve->add_option("--speed", a.speed, "Realtime: simulated seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  serve->add_option("--run-dir", a.run_dir, "Private directory for sockets and results (default: a fresh one, 0700)");
  serve->add_option("--duration", a.duration_s, "Stop after this many simulated seconds (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  serve->add_option("--max-wall", a.max_wall_s, "Stop after this many wall seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  serve->add_flag("--bind-any", a.bind_any, "Allow TCP on a non-loopback address");
  serve->add_option("--pacer", a.pacer, "Realtime tick timing: thread (clock_nanosleep) | qtimer")
      ->check(CLI::IsMember({"thread", "qtimer"}))
      ->capture_default_str();
  serve->add_option("--set", a.overrides, "Override a scenario key: key.path=value (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  serve->add_flag("--quiet,-q", a.quiet, "No start line or event lines on stderr");
  serve->add_option("--laser-listen", a.laser_listen,
                    "Seed laser protocol endpoint: unix:PATH or tcp:HOST:PORT (repeatable; default "
                    "unix:RUN_DIR/laser.sock when a vessel carries a laser)")
      ->type_name("ENDPOINT")
      ->allow_extra_args(false);
  serve->add_flag("--nav{external}", a.nav,
                  "Navigation: --nav starts asvsim-nav as a child process that drives the vessel; --nav=internal runs "
                  "the reference navigation in-process")
      ->check(CLI::IsMember({"external", "internal"}));
  serve->add_option("--nav-program", a.nav_program, "The asvsim-nav executable (default: beside asvsim, or $ASVSIM_NAV)");
  serve->add_option("--nav-vessel", a.nav_vessel, "Vessel index the navigation drives")->capture_default_str();
  return serve;
}

int runServeCommand(int argc, char** argv) {
  const ServeArgs& a = g_args;
  service::ServiceOptions opt;
  try {
    for (const std::string& l : a.listen) {
      service::ListenAddress addr = service::parseListenAddress(l);
      if (addr.kind == service::ListenAddress::Kind::kTcp && !a.bind_any && !service::isLoopbackHost(addr.host)) {
        std::fprintf(stderr,
                     "asvsim: error: --listen %s: %s is not a loopback address; pass --bind-any to listen on it\n",
                     l.c_str(), addr.host.c_str());
        return kExitBadInput;
      }
      opt.listen.push_back(addr);
    }
    for (const std::string& l : a.laser_listen) {
      service::ListenAddress addr = service::parseListenAddress(l);
      addr.protocol = service::ListenAddress::Protocol::kLaser;
      opt.laser_listen.push_back(addr);
    }
  } catch (const service::ServiceError& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  }
  opt.nav_vessel = a.nav_vessel;
  if (a.nav == "internal") opt.nav = service::NavMode::kInternal;
  if (a.nav == "external") {
    opt.nav = service::NavMode::kExternal;
    const std::string program = findNavProgram(a.nav_program);
    if (program.empty()) {
      std::fprintf(stderr, "asvsim: error: --nav: cannot find asvsim-nav (beside asvsim, on PATH or in $ASVSIM_NAV); "
                           "give --nav-program\n");
      return kExitBadInput;
    }
    opt.child_argv = {program, "--connect", "{endpoint}", "--scenario", a.scenario,
                      "--vessel", std::to_string(a.nav_vessel)};
    for (const std::string& o : a.overrides) {
      opt.child_argv.push_back("--set");
      opt.child_argv.push_back(o);
    }
    if (a.quiet) opt.child_argv.push_back("--quiet");
  }
  opt.clock = a.clock == "fast"       ? service::ClockMode::kFast
              : a.clock == "lockstep" ? service::ClockMode::kLockstep
                                      : service::ClockMode::kRealtime;
  opt.pacer = a.pacer == "qtimer" ? service::Pacer::kQtTimer : service::Pacer::kThread;
  opt.speed = a.speed;
  opt.run_dir = a.run_dir;
  if (a.duration_s >= 0.0) opt.duration_s = a.duration_s;
  opt.max_wall_s = a.max_wall_s;
  opt.bind_any = a.bind_any;
  opt.quiet = a.quiet;

  Scenario scenario;
  try {
    scenario = loadScenario(a.scenario, a.overrides);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  }

  QCoreApplication qapp(argc, argv);
  try {
    const service::ServiceReport r = service::runService(scenario, opt);
    std::fprintf(stderr, "%s\n", service::reportLine(r).c_str());
  } catch (const service::ServiceError& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "asvsim: error: %s\n", e.what());
    return kExitRuntime;
  }
  return 0;
}

}  // namespace asvsim::cli
