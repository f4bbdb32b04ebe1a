#include <gtest/gtest.h>

#include "pneuma/core/units.hpp"

using namespace pneuma;

TEST(Units, DurationsAreExactNanoseconds) {
  std::string why;
  EXPECT_EQ(parse_duration_ns("1ms", why), 1000000);
  EXPECT_EQ(parse_duration_ns("0.001", why), 1000000);
  EXPECT_EQ(parse_duration_ns("20s", why), 20000000000LL);
  EXPECT_EQ(parse_duration_ns("250us", why), 250000);
  EXPECT_EQ(parse_duration_ns("1.5 ms", why), 1500000);
  EXPECT_FALSE(parse_duration_ns("0.1ns", why));
  EXPECT_NE(why.find("whole number of nanoseconds"), std::string::npos);
  EXPECT_FALSE(parse_duration_ns("3 parsecs", why));
  EXPECT_NE(why.find("unknown time unit"), std::string::npos);
}

TEST(Units, ConvertsToTheDeclaredUnit) {
  std::string why;
  EXPECT_DOUBLE_EQ(*convert_to("100mm", "m", why), 0.1);
  EXPECT_DOUBLE_EQ(*convert_to("10N/mm", "N/m", why), 10000.0);
  EXPECT_DOUBLE_EQ(*convert_to("4bar", "Pa", why), 4e5);
  EXPECT_NEAR(*convert_to("180deg", "rad", why), 3.141592653589793, 1e-15);
  EXPECT_DOUBLE_EQ(*convert_to("2.5", "m", why), 2.5);
  EXPECT_DOUBLE_EQ(*convert_to("1e-3", "s", why), 1e-3);
  EXPECT_FALSE(convert_to("3Hz", "m", why));
  EXPECT_NE(why.find("does not convert"), std::string::npos);
  EXPECT_FALSE(convert_to("abc", "m", why));
}

TEST(Units, FormatsSecondsExactly) {
  EXPECT_EQ(format_seconds(1000000), "0.001");
  EXPECT_EQ(format_seconds(12000000000LL), "12");
  EXPECT_EQ(format_seconds(1234567891), "1.234567891");
  EXPECT_EQ(format_seconds(0), "0");
}
