// Units with dimensions: the parser, conversions, durations, and the rule that
// decides whether an output may feed an input.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include "pneuma/base/units.hpp"

using namespace pneuma;

namespace {

double to(const std::string& text, const std::string& unit) {
  std::string why;
  const auto v = convert_to(text, unit, why);
  EXPECT_TRUE(v.has_value()) << text << " -> " << unit << ": " << why;
  return v.value_or(-12345.0);
}

std::string refusal(const std::string& text, const std::string& unit) {
  std::string why;
  const auto v = convert_to(text, unit, why);
  EXPECT_FALSE(v.has_value()) << text << " -> " << unit << " gave " << v.value_or(0);
  return why;
}

std::int64_t ns(const std::string& text) {
  std::string why;
  const auto v = parse_duration_ns(text, why);
  EXPECT_TRUE(v.has_value()) << text << ": " << why;
  return v.value_or(-1);
}

}  // namespace

TEST(Units, DurationsAreExactNanoseconds) {
  std::string why;
  EXPECT_EQ(ns("1ms"), 1000000);
  EXPECT_EQ(ns("0.001"), 1000000);
  EXPECT_EQ(ns("1e-3"), 1000000);  // tick: 1e-3 is one millisecond
  EXPECT_EQ(ns("20s"), 20000000000LL);
  EXPECT_EQ(ns("250us"), 250000);
  EXPECT_EQ(ns("250\xC2\xB5s"), 250000);  // µs (micro sign)
  EXPECT_EQ(ns("250\xCE\xBCs"), 250000);  // μs (Greek mu)
  EXPECT_EQ(ns("1.5 ms"), 1500000);
  EXPECT_EQ(ns("2min"), 120000000000LL);
  EXPECT_EQ(ns("1.5h"), 5400000000000LL);
  EXPECT_EQ(ns("3000ps"), 3);  // a whole number of nanoseconds, through the denominator
  EXPECT_EQ(ns("0.1ks"), 100000000000LL);
  EXPECT_FALSE(parse_duration_ns("0.1ns", why));
  EXPECT_NE(why.find("whole number of nanoseconds"), std::string::npos);
  EXPECT_FALSE(parse_duration_ns("1500ps", why));
  EXPECT_NE(why.find("whole number of nanoseconds"), std::string::npos);
  EXPECT_FALSE(parse_duration_ns("3 parsecs", why));
  EXPECT_NE(why.find("unknown time unit 'parsecs'"), std::string::npos) << why;
  EXPECT_FALSE(parse_duration_ns("5Hz", why));
  EXPECT_NE(why.find("'Hz' is no unit of time (it is a frequency)"), std::string::npos) << why;
  EXPECT_FALSE(parse_duration_ns("5m", why));
  EXPECT_NE(why.find("it is a length"), std::string::npos) << why;
  EXPECT_FALSE(parse_duration_ns("100000000000000000000000000000000min", why));
  EXPECT_NE(why.find("too large"), std::string::npos) << why;
}

TEST(Units, ConvertsToTheDeclaredUnit) {
  EXPECT_EQ(to("100mm", "m"), 0.1);  // exact: divided by 1000, not multiplied by 0.001
  EXPECT_EQ(to("10N/mm", "N/m"), 10000.0);
  EXPECT_EQ(to("4bar", "Pa"), 4e5);
  EXPECT_NEAR(to("180deg", "rad"), std::numbers::pi, 1e-15);
  EXPECT_EQ(to("2.5", "m"), 2.5);  // a bare number is in the canonical unit
  EXPECT_EQ(to("1e-3", "s"), 1e-3);
  EXPECT_NE(refusal("3Hz", "m").find("does not convert"), std::string::npos);
  EXPECT_NE(refusal("abc", "m").find("expected a number in m"), std::string::npos);
}

TEST(Units, AnyCompoundOfPrefixedSymbolsParses) {
  EXPECT_EQ(to("2kN*m", "N*m"), 2000.0);
  EXPECT_EQ(to("2kN*m", "N*mm"), 2e6);
  EXPECT_EQ(to("5mN", "N"), 0.005);  // milli-newton, not metre-newton
  EXPECT_EQ(to("3us", "s"), 3e-6);
  EXPECT_EQ(to("1h", "s"), 3600.0);
  EXPECT_EQ(to("90min", "h"), 1.5);
  EXPECT_DOUBLE_EQ(to("1psi", "Pa"), 6894.757293168361);
  EXPECT_DOUBLE_EQ(to("1psi", "bar"), 0.06894757293168361);
  EXPECT_EQ(to("1atm", "kPa"), 101.325);
  EXPECT_EQ(to("2V", "W/A"), 2.0);
  EXPECT_EQ(to("2V", "kg*m^2/(s^3*A)"), 2.0);
  EXPECT_EQ(to("3mV", "V"), 0.003);
  EXPECT_EQ(to("1000N*mm/(rad*s)", "N*m/(rad*s)"), 1.0);
  EXPECT_DOUBLE_EQ(to("0.15dm^3/(s*bar)", "m^3/(s*Pa)"), 1.5e-9);
  EXPECT_EQ(to("1l", "m^3"), 1e-3);
  EXPECT_EQ(to("250ml", "cm^3"), 250.0);
  EXPECT_NEAR(to("90deg/s", "rad/s"), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(to("60rpm", "rad/s"), 2 * std::numbers::pi, 1e-14);
  EXPECT_EQ(to("2kHz", "Hz"), 2000.0);
  EXPECT_EQ(to("2kHz", "1/s"), 2000.0);
  EXPECT_EQ(to("1g*cm^2", "kg*m^2"), 1e-7);
  EXPECT_EQ(to("15N/mm^3", "N/m^3"), 1.5e10);
  EXPECT_EQ(to("3m\xC2\xB2", "m^2"), 3.0);       // m²
  EXPECT_EQ(to("2kN\xC2\xB7m", "N*m"), 2000.0);  // kN·m
  EXPECT_EQ(to("1m/s/s", "m/s^2"), 1.0);         // a/b/c is a/(b·c)
  EXPECT_EQ(to("1m*s^-2", "m/s^2"), 1.0);
  EXPECT_EQ(to("1m*s^(-2)", "m/s^2"), 1.0);
  EXPECT_EQ(to("50%", ""), 0.5);
  EXPECT_EQ(to("50%", "%"), 50.0);
  EXPECT_EQ(to("1hPa", "Pa"), 100.0);  // hecto, while h alone is the hour
  EXPECT_EQ(to("1dam", "m"), 10.0);
  EXPECT_EQ(to("1mbar", "Pa"), 100.0);
  EXPECT_EQ(to("1J/(kg*K)", "m^2/(s^2*K)"), 1.0);
  EXPECT_EQ(to("3 mm", "m"), 0.003);
}

TEST(Units, TheRadianIsADimensionOfItsOwn) {
  // SI would let rad/s become Hz and N*m/rad become N*m: a 2π slip nobody is told about
  EXPECT_NE(refusal("1rad/s", "Hz").find("'rad/s' (angular velocity) does not convert to 'Hz' (frequency)"),
            std::string::npos);
  EXPECT_NE(refusal("1N*m/rad", "N*m").find("(rotational stiffness) does not convert"), std::string::npos);
  EXPECT_NE(refusal("20deg", "").find("'deg' (angle) does not convert to a plain number"), std::string::npos);
}

TEST(Units, RefusalsNameTheUnitGivenAndTheOneExpected) {
  EXPECT_EQ(refusal("2N", "N*m"), "unit 'N' (force) does not convert to 'N*m' (torque or energy)");
  EXPECT_EQ(refusal("2mm", "Hz"), "unit 'mm' (length) does not convert to 'Hz' (frequency)");
  EXPECT_EQ(refusal("1kg*m", "N"), "unit 'kg*m' (kg*m) does not convert to 'N' (force)");
  EXPECT_EQ(refusal("3furlong", "m"), "unknown unit 'furlong'; expected a length such as m");
  EXPECT_NE(refusal("3Nm", "N*m").find("unknown unit 'Nm' (a product is written with '*': N*m)"), std::string::npos);
  EXPECT_NE(refusal("1J/kg*K", "J/(kg*K)").find("ambiguous"), std::string::npos);
  EXPECT_NE(refusal("1m2", "m^2").find("write a power with '^' (m^2)"), std::string::npos);
  EXPECT_NE(refusal("1N*(m", "N*m").find("missing ')'"), std::string::npos);
  EXPECT_NE(refusal("1m^0", "m").find("whole power"), std::string::npos);
  EXPECT_NE(refusal("1((m^9)^9)^9", "m").find("too large a power"), std::string::npos);
  std::string many = "1m";
  for (int k = 0; k < 200; ++k) many += "*m";
  EXPECT_NE(refusal(many, "m").find("too large a power"), std::string::npos);
  // a dimensionless quotient has no exponent to bound it: its power of ten and its factor are
  std::string tens = "Ym/m";
  for (int k = 0; k < 8; ++k) tens = "(" + tens + ")^9";
  EXPECT_NE(refusal("1" + tens + "*" + tens + "*" + tens, "1").find("too large a power"), std::string::npos);
  EXPECT_NE(refusal("1(((psi/Pa)^9)^9)^9", "1").find("too large a power"), std::string::npos);
  EXPECT_NE(refusal("1(((Pa/psi)^9)^9)^9", "1").find("too large a power"), std::string::npos);
  EXPECT_NE(refusal("1mmin", "s").find("unknown unit 'mmin'"), std::string::npos);  // min takes no prefix
  EXPECT_NE(refusal("1N m", "N*m").find("unexpected 'm'"), std::string::npos);
  std::string why;
  EXPECT_FALSE(convert_to("1m", "furlong", why));  // the target itself does not parse
  EXPECT_EQ(why, "unknown unit 'furlong'");
}

TEST(Units, SameUnitMeansSameDimensionAndScale) {
  std::string why;
  const auto u = [&](const char* t) { return parse_unit(t, why).value(); };
  EXPECT_TRUE(same_unit(u("N*m"), u("m*N")));
  EXPECT_TRUE(same_unit(u("Hz"), u("1/s")));
  EXPECT_TRUE(same_unit(u("N*s^2/m"), u("kg")));
  EXPECT_TRUE(same_unit(u("kPa"), u("kN/m^2")));
  EXPECT_FALSE(same_unit(u("m"), u("mm")));
  EXPECT_FALSE(same_unit(u("N"), u("N*m")));
  EXPECT_DOUBLE_EQ(unit_ratio(u("m"), u("mm")), 1000.0);
  EXPECT_EQ(describe_dimension(u("N/mm").dim), "stiffness");
  EXPECT_EQ(describe_dimension(u("kg*m").dim), "kg*m");
  EXPECT_EQ(describe_dimension(u("m^-1*s").dim), "s/m");
  EXPECT_EQ(describe_dimension(u("1/(m*s)").dim), "1/(m*s)");
  EXPECT_TRUE(known_unit("N*m/(rad*s)"));
  EXPECT_TRUE(known_unit(""));
  EXPECT_FALSE(known_unit("N*m/(rad"));
}

TEST(Units, PortsListOneUnitPerEqualShareOfTheirElements) {
  std::string why;
  EXPECT_TRUE(check_port_unit("N, N*m", 6, why));
  EXPECT_TRUE(check_port_unit("", 6, why));
  EXPECT_FALSE(check_port_unit("N, N*m", 5, why));
  EXPECT_NE(why.find("do not share the port's 5 elements evenly"), std::string::npos) << why;
  EXPECT_FALSE(check_port_unit("N, furlong", 6, why));
  EXPECT_NE(why.find("unknown unit 'furlong'"), std::string::npos) << why;
  EXPECT_FALSE(check_port_unit("N,,N", 6, why));
  EXPECT_EQ(element_unit("N, N*m", 6, 2), "N");
  EXPECT_EQ(element_unit("N, N*m", 6, 3), "N*m");
  EXPECT_EQ(element_unit("m", 3, 2), "m");
}

TEST(Units, AnOutputFeedsAnInputOnlyInTheSameUnit) {
  EXPECT_EQ(unit_conflict("m", 1, -1, "m", 1), "");
  EXPECT_EQ(unit_conflict("N*m", 1, -1, "m*N", 1), "");
  EXPECT_EQ(unit_conflict("", 1, -1, "m", 1), "");  // undeclared wires to anything
  EXPECT_EQ(unit_conflict("m", 1, -1, "", 1), "");
  EXPECT_EQ(unit_conflict("m", 1, -1, "mm", 1),
            "1 m is 1000 mm, and a connection does not convert: declare the same unit or scale with a basic.gain");
  EXPECT_EQ(unit_conflict("N", 1, -1, "N*m", 1), "N (force) is not N*m (torque or energy)");
  EXPECT_EQ(unit_conflict("rad", 1, -1, "1", 1), "rad (angle) is not 1 (dimensionless)");
  EXPECT_EQ(unit_conflict("N, N*m", 6, 2, "N", 1), "");  // Fz of a wrench
  EXPECT_EQ(unit_conflict("N, N*m", 6, 4, "N", 1), "N*m (torque or energy) is not N (force)");
  EXPECT_EQ(unit_conflict("N, N*m", 6, -1, "N, N*m", 6), "");
  EXPECT_EQ(unit_conflict("N, N*m", 6, -1, "N", 6), "element 3: N*m (torque or energy) is not N (force)");
  EXPECT_EQ(unit_conflict("m", 2, -1, "rad", 2), "m (length) is not rad (angle)");
}

// Random text of the parser's own characters: never a crash (ASan runs this too), and
// whatever parses converts to itself exactly.
TEST(Units, RandomUnitTextIsParsedOrRefusedNeverMisread) {
  static const std::vector<std::string> pieces = {"m",        "k",        "N",    "s", "*",   "/",  "^",   "2",
                                                  "-",        "(",        ")",    " ", "1",   "Pa", "rad", "\xC2\xB5",
                                                  "\xC2\xB2", "\xC2\xB7", "\xC2", "%", "deg", "h",  "9",   "."};
  std::uint64_t x = 88172645463325252ull;
  int parsed = 0;
  for (int n = 0; n < 20000; ++n) {
    std::string text;
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    for (std::uint64_t len = 1 + x % 7, k = 0; k < len; ++k) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      text += pieces[x % pieces.size()];
    }
    std::string why;
    const auto u = parse_unit(text, why);
    if (!u) {
      EXPECT_FALSE(why.empty()) << text;
      continue;
    }
    ++parsed;
    EXPECT_TRUE(same_unit(*u, *u)) << text;
    const auto v = convert_to("3 " + text, *u, "", why);
    ASSERT_TRUE(v.has_value()) << text << ": " << why;
    EXPECT_NEAR(*v, 3.0, 1e-9) << text;
  }
  EXPECT_GT(parsed, 500);  // the alphabet makes real units often enough to mean something
}

TEST(Units, FormatsSecondsExactly) {
  EXPECT_EQ(format_seconds(1000000), "0.001");
  EXPECT_EQ(format_seconds(12000000000LL), "12");
  EXPECT_EQ(format_seconds(1234567891), "1.234567891");
  EXPECT_EQ(format_seconds(0), "0");
}
