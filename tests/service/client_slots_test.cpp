// The service's slots with real sockets (issue 14): connections that never
// say hello are closed after the hello deadline, greeted ones that do nothing
// after the idle limit, an authenticated client gets in through the reserve
// while the normal slots are full, and a slow reader that resumes reads at
// most about the back-pressure bound's worth of stale state.

#include <gtest/gtest.h>

#include <memory>

#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

service::ServiceOptions slotsListen(const fs::path& dir) {
  service::ServiceOptions opt;
  opt.listen = {service::parseListenAddress("tcp:127.0.0.1:0"),
                service::parseListenAddress("unix:" + (dir / "slots.sock").string())};
  return opt;
}

/// The next message is a fatal error whose message contains `what`, then the connection ends.
void expectClosedWith(LineClient& c, const std::string& what, double timeout_s) {
  const auto m = c.read(timeout_s);
  ASSERT_TRUE(m.has_value()) << "no error line before " << timeout_s << " s";
  EXPECT_EQ((*m)["type"], "error") << m->dump();
  EXPECT_TRUE((*m)["fatal"].get<bool>()) << m->dump();
  EXPECT_NE((*m)["message"].get<std::string>().find(what), std::string::npos) << m->dump();
  EXPECT_FALSE(c.readLine(5.0).has_value());
  EXPECT_TRUE(c.eof());
}

TEST(ClientSlots, SilentConnectionsAreClosedAfterTheHelloDeadlineAndARealClientGetsIn) {
  TempDir tmp("slots_hello");
  service::ServiceOptions opt = slotsListen(tmp.path);
  opt.max_clients = 3;
  opt.reserved_clients = 0;
  opt.hello_timeout_s = 0.5;
  ServedScenario srv(stillWaterScenario(600.0), opt, tmp.path / "run");
  const std::string tcp = srv.endpoint("tcp:");
  std::vector<std::unique_ptr<LineClient>> silent;
  for (int i = 0; i < 3; ++i) {
    silent.push_back(std::make_unique<LineClient>(tcp));
    ASSERT_TRUE(silent.back()->connected());
  }
  // every slot is held: one more is refused at once
  LineClient locked_out(tcp);
  expectClosedWith(locked_out, "too many clients", 5.0);
  for (auto& s : silent) expectClosedWith(*s, "no valid hello within 0.5 s", 5.0);
  LineClient real(tcp);
  EXPECT_EQ(real.hello("real", "controller", srv.token())["type"], "welcome");
}

TEST(ClientSlots, AnAuthenticatedClientGetsInThroughTheReserveWhileTheSlotsAreFull) {
  TempDir tmp("slots_reserve");
  service::ServiceOptions opt = slotsListen(tmp.path);
  opt.max_clients = 2;
  opt.reserved_clients = 1;
  ServedScenario srv(stillWaterScenario(600.0), opt, tmp.path / "run");
  const std::string tcp = srv.endpoint("tcp:"), unix_ep = srv.endpoint("unix:");
  LineClient a(tcp), b(tcp);
  EXPECT_EQ(a.hello("a", "observer", srv.token())["type"], "welcome");
  EXPECT_EQ(b.hello("b", "observer", srv.token())["type"], "welcome");
  // a third over TCP without the token: refused at its hello (TCP needs the token), so it never
  // keeps the reserved slot it came in on
  LineClient third(tcp);
  third.send({{"type", "hello"}, {"version", 1}, {"client", "third"}, {"role", "controller"}});
  expectClosedWith(third, "needs the access token", 5.0);
  // one that holds the reserved slot without a hello yields it to an authenticated one
  LineClient squatter(tcp);
  ASSERT_TRUE(squatter.connected());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  LineClient controller(unix_ep);
  EXPECT_EQ(controller.hello("controller", "controller")["type"], "welcome");
  expectClosedWith(squatter, "reserved slot was taken by an authenticated client", 5.0);
  EXPECT_TRUE(controller.send({{"type", "actuators"}, {"vessel", 0}, {"rudder_deg", 0}, {"nl_rpm", 100},
                               {"nr_rpm", 100}}));
  controller.send({{"type", "ping"}, {"id", 7}});
  const auto pong = controller.readType("pong");
  EXPECT_TRUE(pong.has_value());
  // the normal clients were not disturbed
  a.send({{"type", "ping"}, {"id", 1}});
  EXPECT_TRUE(a.readType("pong").has_value());
}

TEST(ClientSlots, AnIdleClientIsClosedAndAReadingOrPingingOneIsNot) {
  TempDir tmp("slots_idle");
  service::ServiceOptions opt = slotsListen(tmp.path);
  opt.idle_timeout_s = 0.6;
  ServedScenario srv(stillWaterScenario(600.0), opt, tmp.path / "run");
  const std::string tcp = srv.endpoint("tcp:");
  LineClient idle(tcp), reader(tcp), pinger(tcp);
  EXPECT_EQ(idle.hello("idle", "observer", srv.token())["type"], "welcome");
  EXPECT_EQ(reader.hello("reader", "observer", srv.token())["type"], "welcome");
  EXPECT_EQ(pinger.hello("pinger", "observer", srv.token())["type"], "welcome");
  reader.send({{"type", "subscribe"}, {"topics", {"state"}}});
  // 2.5 s, four idle limits: the reader reads its states, the pinger pings, the idle one does nothing
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(2500);
  int pongs = 0;
  while (std::chrono::steady_clock::now() < until) {
    pinger.send({{"type", "ping"}, {"id", pongs}});
    if (pinger.readType("pong", 2.0)) ++pongs;
    while (reader.readLine(0.0)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    while (reader.readLine(0.0)) {
    }
  }
  EXPECT_GE(pongs, 10);
  expectClosedWith(idle, "idle: nothing received from this client", 1.0);
  EXPECT_TRUE(reader.readType("state", 2.0).has_value());
  pinger.send({{"type", "ping"}, {"id", 99}});
  EXPECT_TRUE(pinger.readType("pong", 2.0).has_value());
}

TEST(ClientSlots, ASlowReaderThatResumesReadsAtMostTheBoundsWorthOfStaleState) {
  TempDir tmp("slots_stale");
  service::ServiceOptions opt;
  opt.skip_state_bytes = 16 * 1024;
  opt.speed = 10.0;
  ServedScenario srv(stillWaterScenario(600.0), opt, tmp.path / "run");
  LineClient c(srv.endpoints()[0].get<std::string>());
  const double period_s = c.hello("slow", "observer")["control_period_s"].get<double>();
  c.send({{"type", "subscribe"}, {"topics", {"state"}}});
  std::size_t line_bytes = 0;
  for (int i = 0; i < 40; ++i) {
    const auto l = c.readLine();
    ASSERT_TRUE(l.has_value());
    line_bytes = std::max(line_bytes, l->size() + 1);
  }
  // stop reading: 2 s wall are 20 s simulated at --speed 10
  std::this_thread::sleep_for(std::chrono::seconds(2));
  // the states written before it stopped come first (what is in a socket cannot be taken back), then,
  // after the skipped ones, fresh states
  std::optional<double> first_t, last_stale_t, fresh_t;
  while (!fresh_t) {
    const auto m = c.read(5.0);
    ASSERT_TRUE(m.has_value());
    if ((*m)["type"] != "state") continue;
    const double t = (*m)["t_s"].get<double>();
    if (!first_t) first_t = t;
    if (last_stale_t && t - *last_stale_t > 1.5 * period_s) fresh_t = t;
    else last_stale_t = t;
  }
  // the pause was 20 s simulated: the fresh state is that far on
  EXPECT_GE(*fresh_t - *first_t, 10.0);
  // what was held for it (service and kernel) is at most skip_state_bytes and a line: so many periods
  const double stale_states = static_cast<double>(opt.skip_state_bytes) / static_cast<double>(line_bytes) + 4.0;
  EXPECT_LE(*last_stale_t - *first_t, stale_states * period_s)
      << "stale states from t = " << *first_t << " s to " << *last_stale_t << " s, the fresh one at " << *fresh_t
      << " s; a state line is " << line_bytes << " bytes";
  std::printf("stale state after a 20 s (simulated) pause: %.2f s simulated (%zu-byte lines, bound %.2f s)\n",
              *last_stale_t - *first_t, line_bytes, stale_states * period_s);
}

}  // namespace
}  // namespace asvsim::testing
