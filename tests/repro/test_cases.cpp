// The case files of configs/paper/: names follow figNN_PLANT[_OBJECT]_CONTROLLER, every
// figure has its three controllers on both plants, every graph loads.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "cases.hpp"
#include "graph_fixture.hpp"

using namespace pneuma::reproduce;

namespace {
const std::string kDir = std::string(PNEUMA_SOURCE_DIR) + "/configs/paper";
}

TEST(ReproCases, NamesParse) {
  CaseId id;
  ASSERT_TRUE(parse_case_name("fig14_wrist_ball_working", id));
  EXPECT_EQ(id.figure, "fig14");
  EXPECT_EQ(id.plant, "wrist");
  EXPECT_EQ(id.object, "ball");
  EXPECT_EQ(id.controller, "working");
  EXPECT_EQ(id.group(), "fig14_wrist");
  ASSERT_TRUE(parse_case_name("fig06_servo_paper", id));
  EXPECT_EQ(id.object, "");
  EXPECT_FALSE(parse_case_name("fig6_servo_paper", id));
  EXPECT_FALSE(parse_case_name("fig06_robot_paper", id));
  EXPECT_FALSE(parse_case_name("fig06_servo_fuzzy", id));
  EXPECT_FALSE(parse_case_name("servo", id));
}

TEST(ReproCases, EveryFigureHasEveryControllerOnEveryPlantAndTheGlobSelects) {
  const auto all = discover_cases(kDir, "*");
  std::map<std::string, std::set<std::string>> by_group;
  for (const auto& c : all) by_group[c.group()].insert(c.object + "/" + c.controller);
  // figs 4–11 and 14–16 on the servo, the wrist (cascade) and the wrist with the paper's
  // inner loop (wristmfac: conventional and working HA only)
  EXPECT_EQ(by_group.size(), 33u);
  for (const auto& [g, s] : by_group) {
    const bool experiment = g.rfind("fig1", 0) == 0 && g[4] >= '4';
    const bool mfac = g.find("_wristmfac") != std::string::npos;
    EXPECT_EQ(s.size(), (experiment ? 3u : 1u) * (mfac ? 2u : (experiment ? 3u : 4u))) << g;
  }
  EXPECT_EQ(all.size(), 16u * 4 + 6u * 9 + 8u * 2 + 3u * 6);
  EXPECT_EQ(discover_cases(kDir, "fig06_wristmfac_*").size(), 2u);
  EXPECT_EQ(discover_cases(kDir, "fig06_servo_*").size(), 4u);
  EXPECT_EQ(discover_cases(kDir, "fig1[456]_wrist_tong_*").size(), 9u);
  EXPECT_THROW(discover_cases(kDir + "/nope", "*"), std::runtime_error);
}

TEST(ReproCases, EveryGraphLoads) {
  for (const auto& c : discover_cases(kDir, "*")) {
    const auto d = pneuma::testing::check_file(c.file);
    EXPECT_TRUE(d.empty()) << c.name << ": " << (d.empty() ? "" : d.front().str());
  }
}
