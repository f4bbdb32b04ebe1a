// What every valve driver shares (model/valve_outputs.hpp), through each of them: the
// safe state on a fault, latched whatever the inputs ask, in both choices of safe_state,
// the switch counter, and durations that must be whole periods of the block.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "pneuma/runtime/graph.hpp"
#include "pneuma/testing/block_harness.hpp"

namespace {

using pneuma::BlockHarness;

// Each driver with inputs that open its valves: a full fill command on every muscle.
struct Driver {
  std::string type;
  void (*drive)(BlockHarness&);
};
const std::vector<Driver> kDrivers = {
    {"valve_pwm.pwm", [](BlockHarness& h) { h.fix("duty", {1, 0, 1, 0, 1, 0, 1, 0}); }},
    {"valve_pwm.modes", [](BlockHarness& h) { h.fix("command", {1, 1, 1, 1}); }},
    {"pneumatic.pressure",
     [](BlockHarness& h) { h.fix("p_ref", {4e5, 4e5, 4e5, 4e5}).fix("p", {0.0, 0.0, 0.0, 0.0}).fix("contact", false); }},
};

TEST(ValveOutputs, EveryDriverLatchesItsSafeStateAndCountsTheSwitches) {
  for (const auto& d : kDrivers)
    for (const std::string safe : {"exhaust", "hold"}) {
      BlockHarness h(d.type, {{"safe_state", safe}});
      d.drive(h);
      h.tick(5);
      EXPECT_EQ(h.output("valves", 0), 1.0) << d.type << ": the inlet of m1 fills";
      const double switches = h.output("switches", 0);
      h.enter_safe_state("test");
      for (int k = 0; k < 20; ++k) {
        h.tick();
        for (std::size_t v = 0; v < 8; ++v)
          ASSERT_EQ(h.output("valves", v), (safe == "exhaust" && v % 2 == 1) ? 1.0 : 0.0)
              << d.type << " safe_state " << safe << ", valve " << v << ", tick " << k;
      }
      EXPECT_EQ(h.output("switches", 0), switches + 1) << d.type << ": the inlet closed once";
      EXPECT_EQ(h.output("switches", 1), safe == "exhaust" ? 1.0 : 0.0) << d.type;
    }
}

TEST(ValveOutputs, DurationsAreWholePeriodsOfTheBlock) {
  for (const auto& [type, param, value] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"valve_pwm.pwm", "period", "41ms"}, {"valve_pwm.modes", "period", "10.5ms"}, {"valve_pwm.modes", "min_pulse", "3ms"},
           {"pneumatic.pressure", "valve_delay", "10.5ms"}, {"pneumatic.pressure", "min_pulse", "3ms"}}) {
    try {
      BlockHarness h(type, {{param, value}}, {.period = "2ms"});
      ADD_FAILURE() << type << "." << param << " = " << value << " on a 2 ms block was accepted";
    } catch (const pneuma::GraphError& e) {
      EXPECT_NE(std::string(e.what()).find("parameter '" + param +
                                           "' must be a whole number of the block's periods (0.002 s)"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
