#include <gtest/gtest.h>

#include <thread>

#include "pneuma/spsc_queue.hpp"

namespace {

TEST(SpscQueue, FullAndEmpty) {
  pneuma::SpscQueue<int> q(3);  // rounds up to 4
  EXPECT_EQ(q.capacity(), 4u);
  int v = 0;
  EXPECT_FALSE(q.try_pop(v));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.try_push(i));
  EXPECT_FALSE(q.try_push(99));
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.try_pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(q.try_pop(v));
}

TEST(SpscQueue, TwoThreadsKeepOrderAndLoseNothing) {
  pneuma::SpscQueue<std::uint64_t> q(64);
  constexpr std::uint64_t kN = 2000000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN;)
      if (q.try_push(i)) ++i;
  });
  std::uint64_t expect = 0, v = 0, sum = 0;
  bool ordered = true;
  while (expect < kN)
    if (q.try_pop(v)) {
      ordered = ordered && v == expect;
      sum += v;
      ++expect;
    }
  producer.join();
  EXPECT_TRUE(ordered);
  EXPECT_EQ(sum, kN * (kN - 1) / 2);
}

}  // namespace
