// The `roles:` section: names a tool finds signals by, checked when the graph is built.
#include <gtest/gtest.h>

#include "graph_fixture.hpp"

using pneuma::testing::check_yaml;
using pneuma::testing::load_yaml;

namespace {
const char* kGraph = R"(tick: 1ms
blocks:
  src: {type: basic.constant, params: {value: [1, 2, 3]}}
  k:   {type: basic.gain, params: {k: 2, size: 3}, inputs: {u: src.y}}
  s:   {type: basic.sum, params: {signs: "+-"}, inputs: {u1: "k.y[2]", u2: 0.25}}
)";
}

TEST(GraphRoles, ARoleNamesAnOutputOrWhatAnInputReads) {
  auto g = load_yaml(std::string(kGraph) + "roles: {scaled: k.y, last: \"k.y[2]\", fed: s.u1, offset: s.u2}\n");
  g->activate();
  g->tick();
  const auto scaled = g->role_signals("scaled");
  ASSERT_TRUE(scaled);
  ASSERT_EQ(scaled->size(), 3u);
  EXPECT_EQ((*scaled)[1].read(), 4.0);
  EXPECT_EQ(g->role_signals("last")->front().read(), 6.0);
  EXPECT_EQ(g->role_signals("fed")->front().read(), 6.0);    // the input reads k.y[2]
  EXPECT_EQ(g->role_signals("offset")->front().read(), 0.25);  // a constant input
  EXPECT_EQ(g->find_role("offset")->signal, "s.u2");
  EXPECT_FALSE(g->role_signals("nope"));
  EXPECT_EQ(g->find_role("nope"), nullptr);
}

TEST(GraphRoles, AnUnknownSignalIsALoadErrorAtTheRole) {
  const auto shape = check_yaml(std::string(kGraph) + "roles: {bad: [1]}\n");
  ASSERT_EQ(shape.size(), 1u);
  EXPECT_EQ(shape[0].loc.line, 6);
  EXPECT_EQ(shape[0].message, "role 'bad' expects BLOCK.PORT or BLOCK.PORT[i], found a list");
  const auto d = check_yaml(std::string(kGraph) + "roles: {scaled: k.z, fed: \"s.u1[1]\", who: q.y}\n");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].loc.line, 6);
  EXPECT_EQ(d[0].loc.col, 17);
  EXPECT_EQ(d[0].message, "role 'scaled': block 'k' has no output 'z'; outputs: y; inputs: u");
  EXPECT_EQ(d[1].message, "role 'fed': index 1 out of range for 's.u1' (double)");
  EXPECT_EQ(d[2].message, "role 'who': no block named 'q'");
}
