// `asvsim serve` and what is on disk and in its log (issue 14): a Unix
// socket path that holds something else is left alone, a live socket is "in
// use", a stale one is re-used; a refused listener leaves no empty run
// directory; a client's name cannot forge log lines.

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>

#include <cstdlib>

#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

/// `asvsim serve ARGS` to its end; its stderr in `err`. The exit code.
int serve(const std::string& args, const fs::path& err, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(ASVSIM_CLI) + " serve " + args + " 2>" + err.string() + " >/dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string scenarioPath(const std::string& rel) { return std::string(ASVSIM_SOURCE_DIR) + "/scenarios/" + rel; }
const std::string kAutopilot = scenarioPath("validation/4.1-autopilot.yaml");
const std::string kFastShort = " --clock fast --duration 1 --max-wall 30 -q";

/// Waits for RUN/endpoints.json of a server started in the background.
bool waitForEndpoints(const fs::path& run, Process& p) {
  for (int i = 0; i < 2000; ++i) {
    if (fs::exists(run / "endpoints.json")) return true;
    if (p.waitExit(0.0)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(UnixListen, ARegularFileAtThePathIsRefusedAndKept) {
  TempDir tmp("listen_file");
  const fs::path path = tmp.path / "notes.txt";
  std::ofstream(path) << "keep me\n";
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(serve(kAutopilot + " --listen unix:" + path.string() + " --run-dir " + (tmp.path / "run").string() +
                      kFastShort,
                  err),
            2);
  EXPECT_NE(slurp(err).find(path.string() + ": a regular file is there; it is not removed"), std::string::npos)
      << slurp(err);
  EXPECT_EQ(slurp(path), "keep me\n");
}

TEST(UnixListen, ADirectoryAtThePathIsRefusedWithAClearMessage) {
  TempDir tmp("listen_dir");
  const fs::path path = tmp.path / "sock";
  fs::create_directory(path);
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(serve(kAutopilot + " --listen unix:" + path.string() + " --run-dir " + (tmp.path / "run").string() +
                      kFastShort,
                  err),
            2);
  EXPECT_NE(slurp(err).find("--listen unix:" + path.string() + ": a directory is there"), std::string::npos)
      << slurp(err);
  EXPECT_EQ(slurp(err).find("Unknown error"), std::string::npos) << slurp(err);
  EXPECT_TRUE(fs::is_directory(path));
}

TEST(UnixListen, AStaleSocketIsReused) {
  TempDir tmp("listen_stale");
  const fs::path path = tmp.path / "asvsim.sock";
  // a socket file nobody accepts on: what a killed server leaves
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ::close(fd);
  ASSERT_TRUE(fs::is_socket(path));
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(serve(kAutopilot + " --listen unix:" + path.string() + " --run-dir " + (tmp.path / "run").string() +
                      kFastShort,
                  err),
            0)
      << slurp(err);
  EXPECT_NE(slurp(err).find("stopped (duration)"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(path));  // the served socket is removed at the end
}

TEST(UnixListen, ASecondServerOnALiveSocketIsInUseAndTheFirstStaysReachable) {
  TempDir tmp("listen_live");
  const fs::path path = tmp.path / "asvsim.sock";
  const fs::path run1 = tmp.path / "run1";
  Process first({ASVSIM_CLI, "serve", kAutopilot, "--listen", "unix:" + path.string(), "--run-dir", run1.string(),
                 "--max-wall", "30", "-q"},
                tmp.path / "first.txt");
  ASSERT_TRUE(waitForEndpoints(run1, first)) << slurp(tmp.path / "first.txt");
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(serve(kAutopilot + " --listen unix:" + path.string() + " --run-dir " + (tmp.path / "run2").string() +
                      kFastShort,
                  err),
            2);
  EXPECT_NE(slurp(err).find("unix:" + path.string() + ": in use"), std::string::npos) << slurp(err);
  LineClient c("unix:" + path.string());
  ASSERT_TRUE(c.connected());
  EXPECT_EQ(c.hello("after-the-second", "observer")["type"], "welcome");
}

TEST(RunDirectory, ARelativeRunDirectoryIsUsedAsAnAbsolutePath) {
  // a relative --run-dir once reached QLocalServer as a relative name: "Name error"
  TempDir tmp("relative_run_dir");
  const fs::path err = tmp.path / "err.txt";
  EXPECT_EQ(serve(kAutopilot + " --run-dir run/" + kFastShort, err, "cd " + tmp.path.string() + " &&"), 0) << slurp(err);
  const std::string endpoints = slurp(tmp.path / "run" / "endpoints.json");
  EXPECT_NE(endpoints.find("unix:" + (tmp.path / "run" / "asvsim.sock").string()), std::string::npos) << endpoints;
}

TEST(RunDirectory, ARefusedLaserListenLeavesNoRunDirectory) {
  TempDir tmp("laser_refused");
  const HeldLoopbackPort busy;  // a port in use
  const std::string laser = " --laser-listen tcp:127.0.0.1:" + std::to_string(busy.port());
  const std::string sensors = scenarioPath("validation/4.5-sensors.yaml");
  const fs::path err = tmp.path / "err.txt";
  // a --run-dir the service would create
  const fs::path run = tmp.path / "run";
  EXPECT_EQ(serve(sensors + laser + " --run-dir " + run.string() + kFastShort, err), 2);
  EXPECT_NE(slurp(err).find("cannot listen"), std::string::npos) << slurp(err);
  EXPECT_FALSE(fs::exists(run));
  // a fresh one (mkdtemp under $XDG_RUNTIME_DIR)
  const fs::path xdg = tmp.path / "xdg";
  fs::create_directory(xdg);
  EXPECT_EQ(serve(sensors + laser + kFastShort, err, "XDG_RUNTIME_DIR=" + xdg.string()), 2) << slurp(err);
  EXPECT_TRUE(fs::is_empty(xdg)) << fs::directory_iterator(xdg)->path();
  // a --run-dir that was there is kept, as it was
  fs::create_directory(run);
  fs::permissions(run, fs::perms::owner_all);
  EXPECT_EQ(serve(sensors + laser + " --run-dir " + run.string() + kFastShort, err), 2);
  EXPECT_TRUE(fs::is_directory(run));
  EXPECT_TRUE(fs::is_empty(run));
}

TEST(SlotOptions, OutOfRangeValuesAreRefused) {
  TempDir tmp("slot_options");
  const fs::path err = tmp.path / "err.txt";
  for (const std::string bad : {"--hello-timeout 0", "--hello-timeout 4000", "--idle-timeout -1",
                                "--reserved-clients 1001", "--reserved-clients x"}) {
    EXPECT_EQ(serve(kAutopilot + " " + bad + " --run-dir " + (tmp.path / "run").string() + kFastShort, err), 2)
        << bad;
    EXPECT_NE(slurp(err).find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << slurp(err);
    EXPECT_FALSE(fs::exists(tmp.path / "run")) << bad;
  }
  EXPECT_EQ(serve(kAutopilot + " --hello-timeout 2 --idle-timeout 0 --reserved-clients 0 --run-dir " +
                      (tmp.path / "run").string() + kFastShort,
                  err),
            0)
      << slurp(err);
}

TEST(LogEscaping, ControlCharactersInAClientNameCannotForgeLogLines) {
  TempDir tmp("log_inject");
  const fs::path run = tmp.path / "run";
  const fs::path log = tmp.path / "log.txt";
  {
    Process server({ASVSIM_CLI, "serve", kAutopilot, "--run-dir", run.string(), "--max-wall", "30"}, log);
    ASSERT_TRUE(waitForEndpoints(run, server)) << slurp(log);
    LineClient c("unix:" + (run / "asvsim.sock").string());
    ASSERT_TRUE(c.connected());
    const std::string name = "x\x1b[2J\x1b[31m\nasvsim: serve: forged\r\xc2\x9b";
    EXPECT_EQ(c.hello(name, "controller")["type"], "welcome");
    // taking the vessel is an event, logged with the client's name
    c.send({{"type", "subscribe"}, {"topics", {"events"}}});
    c.send({{"type", "actuators"}, {"vessel", 0}, {"rudder_deg", 0}, {"nl_rpm", 100}, {"nr_rpm", 100}});
    std::optional<json> ev;
    while ((ev = c.readType("events")) && (*ev)["kind"] != "controller_claimed") {
    }
    ASSERT_TRUE(ev.has_value());
    // the events carry the escaped name too
    EXPECT_EQ((*ev)["client"], "x\\x1B[2J\\x1B[31m\\nasvsim: serve: forged\\r\\u{9B}") << ev->dump();
    ::kill(server.pid(), SIGTERM);
    EXPECT_TRUE(server.waitExit(10.0));
  }
  const std::string text = slurp(log);
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find("\xc2\x9b"), std::string::npos) << text;
  EXPECT_EQ(text.find("\nasvsim: serve: forged"), std::string::npos) << text;
  std::size_t lines = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find("forged") != std::string::npos) {
      ++lines;
      EXPECT_NE(line.find("by x\\x1B[2J\\x1B[31m\\nasvsim: serve: forged\\r\\u{9B}"), std::string::npos) << line;
    }
  EXPECT_EQ(lines, 1u) << text;
}

}  // namespace
}  // namespace asvsim::testing
