// `inject_fault` (docs/protocol.md section 4) against a real `asvsim serve`
// process: a fault started now or at a later time, for a duration, with the
// scenario's fault keys and checks; its start and end in the `events` topic
// and in summary.json.

#include <gtest/gtest.h>

#include <cmath>

#include "service_test_support.hpp"

namespace asvsim::testing {
namespace {

const std::string kSensors = std::string(ASVSIM_SOURCE_DIR) + "/scenarios/validation/4.5-sensors.yaml";

// `asvsim serve 4.5-sensors.yaml --clock lockstep` and a controller connected to it
class LockstepServe {
 public:
  explicit LockstepServe(const TempDir& tmp)
      : run_(tmp.path / "run"),
        serve_({ASVSIM_CLI, "serve", kSensors, "--clock", "lockstep", "--max-wall", "60", "--run-dir", run_.string()},
               tmp.path / "serve.log") {
    EXPECT_TRUE(waitForFile(run_ / "endpoints.json", 20.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // written atomically, but be safe
    const json ep = json::parse(slurp(run_ / "endpoints.json"));
    client_ = std::make_unique<LineClient>(ep["endpoints"][0].get<std::string>());
    client_->hello("fault-test", "controller");
    client_->send({{"type", "subscribe"}, {"topics", {"state", "events", "laser"}}});
    EXPECT_TRUE(client_->readType("state"));
  }
  LineClient& client() { return *client_; }
  const fs::path& runDir() const { return run_; }
  Process& process() { return serve_; }

  /// Steps n control periods, one at a time (the laser's 8 kB lines of many
  /// periods unread would be skipped beyond 256 KiB: docs/protocol.md section 6);
  /// every message up to the n-th state.
  std::vector<json> step(int n) {
    std::vector<json> out;
    int states = 0;
    while (states < n) {
      client_->send({{"type", "step"}, {"count", 1}});
      const int target = states + 1;
      while (states < target) {
        auto m = client_->read(10.0);
        if (!m) {
          ADD_FAILURE() << "no state after " << states << " of " << n;
          return out;
        }
        if ((*m)["type"] == "state") ++states;
        out.push_back(*m);
      }
    }
    return out;
  }
  /// Sends an inject_fault and returns the reply (ack or error).
  json inject(const json& fault) {
    client_->send({{"type", "inject_fault"}, {"fault", fault}});
    for (;;) {
      auto m = client_->read(10.0);
      if (!m) return json();
      if ((*m)["type"] == "ack" || (*m)["type"] == "error") return *m;
    }
  }

 private:
  fs::path run_;
  Process serve_;
  std::unique_ptr<LineClient> client_;
};

std::vector<json> ofType(const std::vector<json>& msgs, const std::string& type) {
  std::vector<json> out;
  for (const json& m : msgs)
    if (m["type"] == type) out.push_back(m);
  return out;
}

TEST(InjectFault, ARudderJammedNowForOneSecondHoldsTheRudderAndIsLoggedAsItStartsAndEnds) {
  TempDir tmp("inject_rudder");
  LockstepServe s(tmp);
  s.step(10);  // t = 0.5 s
  const json ack = s.inject({{"kind", "rudder_jammed"}, {"angle_deg", 10}, {"duration_s", 1.0}});
  ASSERT_EQ(ack["type"], "ack") << ack;
  EXPECT_EQ(ack["in_reply_to"], "inject_fault");
  EXPECT_EQ(ack["detail"], "rudder_jammed on vessel 0 from t = 0.5 s for 1 s") << ack;
  auto injected = s.client().readType("events");
  ASSERT_TRUE(injected);
  EXPECT_EQ((*injected)["kind"], "fault_injected");
  EXPECT_EQ((*injected)["client"], "fault-test");

  const std::vector<json> during = s.step(20);  // to t = 1.5 s
  const std::vector<json> states = ofType(during, "state");
  ASSERT_EQ(states.size(), 20u);
  for (const json& st : states) EXPECT_NEAR(st["rudder_deg"].get<double>(), 10.0, 1e-9) << st["t_s"];
  const std::vector<json> after = s.step(20);
  // the scenario's controller commands 0: the rudder swings back once the jam ends
  EXPECT_LT(std::abs(ofType(after, "state").back()["rudder_deg"].get<double>()), 1.0);

  std::vector<json> events = ofType(during, "events");
  for (const json& e : ofType(after, "events")) events.push_back(e);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["kind"], "fault_start");
  EXPECT_NEAR(events[0]["t_s"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(events[0]["other"], "rudder_jammed at 10 deg");
  EXPECT_EQ(events[1]["kind"], "fault_end");
  EXPECT_NEAR(events[1]["t_s"].get<double>(), 1.5, 1e-9);

  ::kill(s.process().pid(), SIGTERM);
  ASSERT_TRUE(s.process().waitExit(10.0));
  // summary.json keeps every events message: here the injection, then the fault's start and end
  const json sum = json::parse(slurp(s.runDir() / "summary.json"));
  std::vector<std::string> kinds;
  for (const json& e : sum["events"])
    if (e["kind"] != "controller_claimed") kinds.push_back(e["kind"]);
  EXPECT_EQ(kinds, (std::vector<std::string>{"fault_injected", "fault_start", "fault_end", "stopped"}));
  EXPECT_EQ(sum["events_total"], sum["events"].size());
}

TEST(InjectFault, ALaserFaultAtALaterTimeBlanksTheScansOnlyWhileItLasts) {
  TempDir tmp("inject_laser");
  LockstepServe s(tmp);
  const json ack = s.inject({{"kind", "laser_no_data"}, {"t_s", 1.0}, {"duration_s", 0.5}});
  ASSERT_EQ(ack["type"], "ack") << ack;
  auto blank = [](const json& scan) {
    for (const auto& r : scan["ranges_mm"])
      if (r.get<int>() < 30000) return false;
    return true;
  };
  // the boat 15 m ahead is in every scan outside the fault; inside, every beam reads the 30 m maximum
  int inside = 0, outside = 0, blank_outside = 0, seen_inside = 0;
  for (const json& m : ofType(s.step(60), "laser")) {  // to t = 3 s
    const double t = m["t_s"].get<double>();
    if (std::abs(t - 1.0) < 1e-6 || std::abs(t - 1.5) < 1e-6) continue;  // a scan at the very edge
    if (t > 1.0 && t < 1.5) {
      ++inside;
      seen_inside += blank(m) ? 0 : 1;
    } else {
      ++outside;
      blank_outside += blank(m) ? 1 : 0;
    }
  }
  EXPECT_GE(inside, 18);   // 40 Hz for 0.5 s
  EXPECT_GE(outside, 95);  // the other 2.5 s
  EXPECT_EQ(seen_inside, 0);
  EXPECT_EQ(blank_outside, 0);
}

TEST(InjectFault, BadFaultsAreRefusedNamingTheKeyAndChangeNothing) {
  TempDir tmp("inject_bad");
  LockstepServe s(tmp);
  s.step(20);  // t = 1 s
  struct Case {
    json fault;
    std::string field;
    std::string message_part;
  };
  const std::vector<Case> cases = {
      {{{"kind", "warp_core_breach"}}, "fault.kind", "expected propeller_stuck, propeller_lost"},
      {{{"duration_s", 1}}, "fault", "expected a fault with a kind"},
      {{{"kind", "rudder_jammed"}, {"t_s", 0.5}}, "fault.t_s", "at or after the simulated time now (1 s)"},
      {{{"kind", "rudder_jammed"}, {"angle_deg", 90}}, "fault.angle_deg", "expected a number in"},
      {{{"kind", "propeller_lost"}}, "fault", "expected a propeller (left or right)"},
      {{{"kind", "rudder_jammed"}, {"rpm", 100}}, "fault.rpm", ""},
      {{{"kind", "rudder_jammed"}, {"vessel", 3}}, "fault.vessel", "expected a vessel index in [0, 0]"},
      {{{"kind", "rudder_jammed"}, {"t_s", 500}}, "fault.t_s", "expected a number in [0, 20]"},
      {{{"kind", "rudder_jammed"}, {"duration_s", {1, 2}}}, "fault.duration_s", "expected a string, a number or a boolean"},
  };
  for (const Case& c : cases) {
    const json reply = s.inject(c.fault);
    ASSERT_EQ(reply["type"], "error") << c.fault;
    EXPECT_EQ(reply["field"], c.field) << reply;
    EXPECT_EQ(reply["in_reply_to"], "inject_fault") << reply;
    EXPECT_NE(reply["message"].get<std::string>().find(c.message_part), std::string::npos) << reply;
  }
  s.client().send({{"type", "inject_fault"}, {"fault", "rudder_jammed"}});
  auto e = s.client().readType("error");
  ASSERT_TRUE(e);
  EXPECT_EQ((*e)["field"], "fault");
  // nothing was scheduled: stepping on gives no fault events
  EXPECT_TRUE(ofType(s.step(40), "events").empty());
}

}  // namespace
}  // namespace asvsim::testing
