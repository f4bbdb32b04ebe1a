// bench_control compares the control graph's tick with "the same chain hand-written";
// the ratio means something only if the two compute the same thing. They are held to
// the same u, bit for bit, over 20 s that enter and leave contact (the exit blend of
// working mode acts at every exit; time is n·tick as the graph computes it).
#include <gtest/gtest.h>

#include <string>

#include "control_chain.hpp"
#include "graph_fixture.hpp"

namespace {

TEST(BenchChain, HandWrittenTickIsTheGraphsBitForBit) {
  auto g = pneuma::testing::load_yaml(pneuma::bench::kControlGraph);
  g->activate();
  pneuma::bench::HandChain h;
  std::string why;
  const auto u = g->signals("mfac.u", why);
  const auto contact = g->signals("judge.contact", why);
  const auto xr = g->signals("imp.x_r", why);
  ASSERT_TRUE(u && contact && xr) << why;
  int entries = 0, exits = 0, contact_ticks = 0;
  bool was = false;
  for (int k = 0; k < 20000; ++k) {
    g->tick();
    h.tick();
    ASSERT_EQ((*u)[0].read(), h.u[0]) << "tick " << k;
    ASSERT_EQ((*u)[1].read(), h.u[1]) << "tick " << k;
    ASSERT_EQ((*xr)[1].read(), h.x_r_prev) << "tick " << k;
    const bool in = (*contact)[0].read() != 0.0;
    entries += in && !was;
    exits += was && !in;
    contact_ticks += in;
    was = in;
  }
  // the comparison covered what it is for: contacts, and exits where the blend acts
  EXPECT_GE(entries, 2);
  EXPECT_GE(exits, 2);
  EXPECT_GT(contact_ticks, 5000);
}

}  // namespace
