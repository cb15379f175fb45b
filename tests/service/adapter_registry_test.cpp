// The adapter plug-in interface and its registry (docs/adapters.md): an
// adapter registered here, by this file's one registration line, is built
// from its command-line spec, receives every control period's outputs and
// drives a vessel through the service's arbitration.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <QCoreApplication>
#include <nlohmann/json.hpp>

#include "asvsim/service/adapter.hpp"
#include "asvsim/service/service.hpp"
#include "service/service_test_support.hpp"

namespace asvsim::testing {
namespace {

using service::AdapterSpec;

/// A cruise control as an adapter: from `engage-s` of simulated time it
/// commands `rpm` on both motors of its vessel, until `release-s`, when it
/// hands the vessel back. It checks what it is handed each period.
class CruiseAdapter final : public service::Adapter {
 public:
  CruiseAdapter(std::string endpoint, std::size_t vessel, double rpm, double engage_s, double release_s)
      : endpoint_(std::move(endpoint)), vessel_(vessel), rpm_(rpm), engage_s_(engage_s), release_s_(release_s) {}

  void start(service::AdapterHost& host) override {
    host_ = &host;
    started_ = true;
  }

  void onOutputs(const ScenarioRun& run, const StepOutputs& out) override {
    ++periods_;
    // one sample per vessel, of this period's state
    if (out.samples.size() != run.model().vessels.size()) last_error_ = "samples are not one per vessel";
    if (out.period != run.controlPeriods()) last_error_ = "the outputs of another period";
    if (std::abs(out.samples[vessel_].t_s - run.timeSeconds()) > 1e-9) last_error_ = "a sample of another time";
    if (out.samples[vessel_].t_s <= last_t_s_) last_error_ = "time did not advance between two periods";
    last_t_s_ = out.samples[vessel_].t_s;
    max_u_mps_ = std::max(max_u_mps_, out.samples[vessel_].u_mps);
    if (!engaged_ && last_t_s_ >= engage_s_ && last_t_s_ < release_s_) {
      engaged_ = true;
      commands_.push_back({vessel_, "cruise", ActuatorCommand{0.0, rpm_, rpm_}});
    }
    if (engaged_ && !released_ && last_t_s_ >= release_s_) {
      released_ = true;
      u_at_release_mps_ = out.samples[vessel_].u_mps;
      commands_.push_back({vessel_, "cruise", std::nullopt});
    }
  }

  std::vector<service::AdapterCommand> pollCommands() override {
    ++polls_;
    return std::exchange(commands_, {});
  }

  service::AdapterStatus status() const override {
    service::AdapterStatus st;
    st.kind = "cruise";
    st.endpoint = endpoint_;
    st.up = started_ && !stopped_;
    st.rx = periods_;
    st.tx = (engaged_ ? 1 : 0) + (released_ ? 1 : 0);
    st.last_error = last_error_;
    return st;
  }

  void stop() override { stopped_ = true; }
  std::optional<std::size_t> commandedVessel() const override { return vessel_; }

  std::uint64_t periods() const { return periods_; }
  std::uint64_t polls() const { return polls_; }
  double maxSurge() const { return max_u_mps_; }
  double surgeAtRelease() const { return u_at_release_mps_; }
  bool stopped() const { return stopped_; }
  const std::string& lastError() const { return last_error_; }

 private:
  std::string endpoint_;
  std::size_t vessel_;
  double rpm_, engage_s_, release_s_;
  service::AdapterHost* host_ = nullptr;
  bool started_ = false, stopped_ = false, engaged_ = false, released_ = false;
  std::uint64_t periods_ = 0, polls_ = 0;
  double last_t_s_ = -1.0, max_u_mps_ = 0.0, u_at_release_mps_ = 0.0;
  std::string last_error_;
  std::vector<service::AdapterCommand> commands_;
};

// `--cruise vessel:V --cruise-rpm R --cruise-engage-s T --cruise-release-s T`
std::shared_ptr<service::Adapter> makeCruise(const AdapterSpec& spec) {
  if (!spec.endpoint.starts_with("vessel:"))
    throw service::ServiceError("--cruise " + spec.endpoint + ": expected vessel:INDEX");
  AdapterSpec index = spec;
  index.options = {{"vessel", spec.endpoint.substr(7)}};
  return std::make_shared<CruiseAdapter>(spec.endpoint, index.index("vessel", 0), spec.number("rpm", 600.0),
                                         spec.number("engage-s", 1.0), spec.number("release-s", 1e9));
}

// the one registration line an adapter needs
const service::AdapterRegistration kCruise{"cruise", "a cruise control (test)", makeCruise};

TEST(AdapterRegistry, KnowsTheRegisteredKindAndBuildsItFromItsSpec) {
  const service::AdapterRegistry& reg = service::AdapterRegistry::instance();
  ASSERT_TRUE(reg.has("cruise"));
  EXPECT_EQ(reg.summary("cruise"), "a cruise control (test)");
  const std::vector<std::string> kinds = reg.kinds();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "cruise"), kinds.end());

  AdapterSpec spec;
  spec.kind = "cruise";
  spec.endpoint = "vessel:0";
  spec.options = {{"rpm", service::specNumber(812.5)}};
  const auto a = reg.create(spec);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->status().kind, "cruise");
  EXPECT_EQ(a->status().endpoint, "vessel:0");
  EXPECT_EQ(a->commandedVessel(), std::optional<std::size_t>(0));
}

TEST(AdapterRegistry, UnknownKindsAndBadOptionsAreNamed) {
  const service::AdapterRegistry& reg = service::AdapterRegistry::instance();
  AdapterSpec spec;
  spec.kind = "ros3";
  try {
    reg.create(spec);
    FAIL() << "an unknown kind was built";
  } catch (const service::ServiceError& e) {
    EXPECT_NE(std::string(e.what()).find("no adapter \"ros3\"; registered: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cruise"), std::string::npos) << e.what();
  }
  spec.kind = "cruise";
  spec.endpoint = "vessel:0";
  spec.options = {{"rpm", "fast"}};
  try {
    reg.create(spec);
    FAIL() << "a bad number was accepted";
  } catch (const service::ServiceError& e) {
    EXPECT_STREQ(e.what(), "--cruise-rpm: expected a number, found \"fast\"");
  }
  spec.endpoint = "boat:0";
  spec.options.clear();
  EXPECT_THROW(reg.create(spec), service::ServiceError);
  EXPECT_THROW(service::AdapterRegistry::instance().add("cruise", "again", makeCruise), std::logic_error);
}

TEST(AdapterRegistry, SpecReadsListsIndicesAndShortestNumbers) {
  AdapterSpec s;
  s.kind = "x";
  s.options = {{"pwm", "1000,1500,2000"}, {"vessel", "2"}, {"bad", "2x"}, {"hz", service::specNumber(0.1)}};
  EXPECT_EQ(s.list("pwm"), (std::vector<std::string>{"1000", "1500", "2000"}));
  EXPECT_TRUE(s.list("none").empty());
  EXPECT_EQ(s.index("vessel", 0), 2u);
  EXPECT_EQ(s.index("none", 7), 7u);
  EXPECT_THROW(s.index("bad", 0), service::ServiceError);
  EXPECT_EQ(s.number("hz", 0.0), 0.1);  // read back exactly
  EXPECT_EQ(service::specNumber(0.1), "0.1");
  EXPECT_EQ(s.text("none", "dflt"), "dflt");
}

// in-process: the service starts the adapter, hands it every period's outputs,
// applies its commands through the arbitration and stops it
TEST(AdapterRegistry, ARegisteredAdapterDrivesAVesselThroughTheService) {
  int argc = 1;
  char name[] = "adapter_registry_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  TempDir dir("adapter_registry");

  AdapterSpec spec;
  spec.kind = "cruise";
  spec.endpoint = "vessel:0";
  spec.options = {{"rpm", "700"}, {"engage-s", "1"}, {"release-s", "6"}};
  auto adapter = std::dynamic_pointer_cast<CruiseAdapter>(service::AdapterRegistry::instance().create(spec));
  ASSERT_NE(adapter, nullptr);

  service::ServiceOptions opt;
  opt.clock = service::ClockMode::kFast;
  opt.run_dir = (dir.path / "run").string();
  opt.quiet = true;
  opt.max_wall_s = 60.0;
  opt.adapters.push_back(adapter);
  const service::ServiceReport r = service::runService(stillWaterScenario(10.0), opt);

  EXPECT_EQ(r.reason, "duration");
  EXPECT_TRUE(adapter->stopped());
  EXPECT_EQ(adapter->lastError(), "");
  // every control period's outputs, and a poll before each period
  EXPECT_EQ(adapter->periods(), r.control_periods);
  EXPECT_GE(adapter->polls(), r.control_periods);
  // its command drove the vessel (still water, the scenario's own controller idle at 0 rpm) ...
  EXPECT_GT(adapter->surgeAtRelease(), 0.3);
  // ... until it handed the vessel back to the scenario's controller: the vessel slows down
  const nlohmann::json sum = nlohmann::json::parse(slurp(dir.path / "run" / "summary.json"));
  const double u_final = sum["vessels"][0]["final"]["u_mps"].get<double>();
  EXPECT_LT(u_final, adapter->surgeAtRelease());
  EXPECT_LT(sum["vessels"][0]["final"]["nl_rpm"].get<double>(), 350.0);
  // the arbitration announced the claim with the adapter's source
  bool claimed = false;
  for (const auto& e : sum["events"])
    claimed = claimed || (e["type"] == "events" && e["kind"] == "controller_claimed" && e["source"] == "cruise");
  EXPECT_TRUE(claimed) << sum["events"].dump();
  // its status at the end is in the report and summary.json
  ASSERT_EQ(r.adapters.size(), 1u);
  EXPECT_EQ(r.adapters[0].kind, "cruise");
  EXPECT_EQ(r.adapters[0].rx, r.control_periods);
  EXPECT_EQ(r.adapters[0].tx, 2u);
  EXPECT_EQ(sum["adapters"][0]["kind"], "cruise");
}

}  // namespace
}  // namespace asvsim::testing
