// The native protocol's codec (pure, no sockets) and the core's world edits:
// every message decodes to its struct, errors name the offending field.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "asvsim/core/units.hpp"
#include "asvsim/io/protocol/codec.hpp"
#include "asvsim/sim/runner.hpp"
#include "asvsim/sim/world_edit.hpp"

namespace asvsim::protocol {
namespace {

using nlohmann::json;

DecodeError decodeError(const std::string& line) {
  auto r = decodeClientMessage(line);
  EXPECT_TRUE(std::holds_alternative<DecodeError>(r)) << line;
  return std::holds_alternative<DecodeError>(r) ? std::get<DecodeError>(r) : DecodeError{};
}

template <class T>
T decodeAs(const std::string& line) {
  auto r = decodeClientMessage(line);
  if (auto* e = std::get_if<DecodeError>(&r)) ADD_FAILURE() << line << ": " << e->field << ": " << e->message;
  const auto* m = std::get_if<ClientMessage>(&r);
  if (!m || !std::holds_alternative<T>(*m)) {
    ADD_FAILURE() << line << " did not decode to the expected type";
    return T{};
  }
  return std::get<T>(*m);
}

TEST(Codec, HelloAndActuators) {
  const Hello h = decodeAs<Hello>(R"({"type":"hello","version":1,"client":"nav","role":"controller"})");
  EXPECT_EQ(h.version, 1);
  EXPECT_EQ(h.client, "nav");
  EXPECT_EQ(h.role, Role::kController);
  const Actuators a = decodeAs<Actuators>(
      R"({"type":"actuators","vessel":0,"rudder_deg":-12.5,"nl_rpm":600,"nr_rpm":550.5,"source":"oa","priority":3})");
  EXPECT_EQ(a.rudder_deg, -12.5);
  EXPECT_EQ(a.nl_rpm, 600.0);
  EXPECT_EQ(a.nr_rpm, 550.5);
  EXPECT_EQ(a.source, "oa");
  EXPECT_EQ(a.priority, 3);
  EXPECT_TRUE(a.step);
  // an unknown extra field is ignored (newer clients may send more)
  decodeAs<Step>(R"({"type":"step","count":3,"future_field":true})");
}

TEST(Codec, RoundTripThroughEncode) {
  Actuators a;
  a.vessel = 1;
  a.rudder_deg = 0.1 + 0.2;  // not representable in few digits: the encoding must be exact
  a.nl_rpm = 612.345678901234;
  a.nr_rpm = -3.0;
  a.step = false;
  const std::string line = encodeClientMessage(a);
  ASSERT_EQ(line.back(), '\n');
  const Actuators b = decodeAs<Actuators>(line.substr(0, line.size() - 1));
  EXPECT_EQ(b.vessel, 1u);
  EXPECT_EQ(b.rudder_deg, a.rudder_deg);
  EXPECT_EQ(b.nl_rpm, a.nl_rpm);
  EXPECT_FALSE(b.step);
}

TEST(Codec, ErrorsNameTheField) {
  EXPECT_EQ(decodeError("this is not json").message, "not valid JSON");
  EXPECT_EQ(decodeError("[1,2]").field, "");
  EXPECT_EQ(decodeError(R"({"version":1})").field, "type");
  EXPECT_EQ(decodeError(R"({"type":"fly"})").field, "type");
  const DecodeError wrong = decodeError(R"({"type":"actuators","rudder_deg":"hard","nl_rpm":0,"nr_rpm":0})");
  EXPECT_EQ(wrong.field, "rudder_deg");
  EXPECT_NE(wrong.message.find("found a string"), std::string::npos) << wrong.message;
  EXPECT_EQ(wrong.type, "actuators");
  EXPECT_EQ(decodeError(R"({"type":"actuators","rudder_deg":0,"nl_rpm":0})").field, "nr_rpm");
  EXPECT_EQ(decodeError(R"({"type":"actuators","rudder_deg":0,"nl_rpm":0,"nr_rpm":0,"vessel":-1})").field, "vessel");
  EXPECT_EQ(decodeError(R"({"type":"hello","version":"1"})").field, "version");
  EXPECT_EQ(decodeError(R"({"type":"hello","version":1,"role":"boss"})").field, "role");
  EXPECT_EQ(decodeError(R"({"type":"subscribe","topics":["state",3]})").field, "topics[1]");
  EXPECT_EQ(decodeError(R"({"type":"set_current","mode":"manual","from_deg":3,"toward_deg":4})").field, "from_deg");
  EXPECT_EQ(decodeAs<SetWind>(R"({"type":"set_wind","mode":"manual","from_deg":270})").edit.toward_deg.value(), 450.0);
  EXPECT_EQ(decodeError(R"({"type":"set_wind","mode":"sometimes"})").field, "mode");
  EXPECT_EQ(decodeError(R"({"type":"step","count":0})").field, "count");
  EXPECT_NE(decodeError(std::string(kMaxLineBytes + 1, ' ')).message.find("too long"), std::string::npos);
}

TEST(Codec, StateCarriesEverySampleColumn) {
  Sample s;
  s.t_s = 1.25;
  s.x_m = 1.0 / 3.0;
  s.heading_deg = 359.5;
  const json j = json::parse(encodeState(0, "hydronet", s));
  EXPECT_EQ(j["type"], "state");
  EXPECT_EQ(j["vessel"], 0);
  EXPECT_EQ(j["name"], "hydronet");
  for (const std::string& c : sampleColumns()) EXPECT_TRUE(j.contains(c)) << c;
  EXPECT_EQ(j["x_m"].get<double>(), 1.0 / 3.0);  // bit-exact through the text
}

TEST(Codec, ErrorAndEventMessages) {
  const json e = json::parse(encodeError("rudder_deg", "expected a number", "actuators", true));
  EXPECT_EQ(e["type"], "error");
  EXPECT_EQ(e["field"], "rudder_deg");
  EXPECT_EQ(e["in_reply_to"], "actuators");
  EXPECT_TRUE(e["fatal"].get<bool>());
  Event ev;
  ev.kind = "controller_lost";
  ev.vessel = 0;
  const json k = json::parse(encodeEvent(ev));
  EXPECT_EQ(k["type"], "events");
  EXPECT_EQ(k["kind"], "controller_lost");
  EXPECT_EQ(k["vessel"], 0);
}

}  // namespace
}  // namespace asvsim::protocol

namespace asvsim {
namespace {

Scenario calmScenario() {
  Scenario sc;
  sc.duration_s = 10.0;
  sc.environment.current.manual = true;
  sc.environment.wind.manual = true;
  sc.environment.waves.mode = WaveParams::Mode::kOff;
  VesselConfig v;
  v.control.direct.push_back({0.0, ActuatorCommand{}});
  sc.vessels.push_back(v);
  return sc;
}

TEST(WorldEdit, ManualCurrentCarriesADriftingHull) {
  ScenarioRun run(calmScenario());
  ASSERT_FALSE(run.applyCurrentEdit(FieldEdit{true, 2.0, 90.0}).has_value());
  for (int i = 0; i < 200; ++i) run.stepControlPeriod();  // 10 s
  const Sample s = run.sample(0);
  // a hull with no thrust moves with the water: 2 kn toward east
  EXPECT_NEAR(s.sog_mps, knotsToMps(2.0), 1e-6);
  EXPECT_NEAR(s.course_deg, 90.0, 1e-6);
  EXPECT_NEAR(s.current_speed_mps, knotsToMps(2.0), 1e-12);
}

TEST(WorldEdit, WindFromIsStoredAsTowardAndRangesAreChecked) {
  ScenarioRun run(calmScenario());
  ASSERT_FALSE(run.applyWindEdit(FieldEdit{true, 10.0, 90.0}).has_value());  // toward east: from the west
  run.stepControlPeriod();
  EXPECT_NEAR(run.sample(0).wind_from_deg, 270.0, 1e-9);
  EXPECT_NEAR(run.sample(0).wind_speed_mps, knotsToMps(10.0), 1e-12);

  const auto too_fast = run.applyWindEdit(FieldEdit{true, kMaxWindSpeedKn + 1.0, 0.0});
  ASSERT_TRUE(too_fast.has_value());
  EXPECT_EQ(too_fast->field, "speed_kn");
  EXPECT_NEAR(run.model().environment.wind.manual_speed_mps, knotsToMps(10.0), 1e-12);  // unchanged
  const auto too_strong = run.applyCurrentEdit(FieldEdit{true, kMaxCurrentSpeedKn + 0.5, 400.0});
  ASSERT_TRUE(too_strong.has_value());
  EXPECT_EQ(too_strong->field, "speed_kn");
  ASSERT_FALSE(run.applyCurrentEdit(FieldEdit{true, 1.0, 400.0}).has_value());  // any angle, wrapped
  run.stepControlPeriod();
  EXPECT_NEAR(run.sample(0).current_toward_deg, 40.0, 1e-9);
  WaveEdit w;
  w.period_s = -1.0;
  EXPECT_EQ(run.applyWaveEdit(w)->field, "period_s");
}

TEST(WorldEdit, ManualWavesTakeTheDispersionLength) {
  ScenarioRun run(calmScenario());
  WaveEdit w;
  w.amplitude_m = 0.2;
  w.period_s = 3.0;
  w.toward_deg = 45.0;
  ASSERT_FALSE(run.applyWaveEdit(w).has_value());
  run.stepControlPeriod();
  const Sample s = run.sample(0);
  EXPECT_NEAR(s.wave_amplitude_m, 0.2, 1e-12);
  EXPECT_NEAR(s.wave_period_s, 3.0, 1e-12);
  EXPECT_NEAR(s.wave_length_m, huntWaveLength(3.0, run.model().environment.waves.depth_m), 1e-9);
}

TEST(WorldEdit, AutoFieldGetsArrowsWhenTheScenarioStartedManual) {
  ScenarioRun run(calmScenario());
  EXPECT_TRUE(run.state().environment.current_arrows.empty());
  ASSERT_FALSE(run.applyCurrentEdit(FieldEdit{false, std::nullopt, std::nullopt}).has_value());
  EXPECT_EQ(run.state().environment.current_arrows.size(),
            static_cast<std::size_t>(run.model().environment.current.rows * run.model().environment.current.cols));
}

TEST(CommandOverride, AnExternalCommandReplacesTheScenarioController) {
  ScenarioRun run(calmScenario());
  run.setCommandOverride(0, ActuatorCommand{0.0, 500.0, 500.0});
  for (int i = 0; i < 1200; ++i) run.stepControlPeriod();  // 60 s
  EXPECT_NEAR(run.sample(0).u_mps, 1.0, 1e-3);  // hydronet: 1 m/s at 500 rpm
  run.setCommandOverride(0, std::nullopt);         // back to the scenario's (zero) schedule
  run.stepControlPeriod();
  EXPECT_EQ(run.sample(0).nl_rpm, 0.0);
}

}  // namespace
}  // namespace asvsim
