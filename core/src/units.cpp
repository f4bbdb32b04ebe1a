#include "pneuma/core/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

namespace pneuma {

namespace {

__extension__ typedef __int128 i128;

struct UnitDef {
  std::string_view name;
  std::string_view dimension;
  double scale;  // value in SI = number * scale
};

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr std::array kUnits{
    UnitDef{"s", "time", 1.0},          UnitDef{"ms", "time", 1e-3},
    UnitDef{"us", "time", 1e-6},        UnitDef{"ns", "time", 1e-9},
    UnitDef{"min", "time", 60.0},       UnitDef{"m", "length", 1.0},
    UnitDef{"mm", "length", 1e-3},      UnitDef{"cm", "length", 1e-2},
    UnitDef{"um", "length", 1e-6},      UnitDef{"rad", "angle", 1.0},
    UnitDef{"deg", "angle", kDeg},      UnitDef{"Pa", "pressure", 1.0},
    UnitDef{"kPa", "pressure", 1e3},    UnitDef{"MPa", "pressure", 1e6},
    UnitDef{"bar", "pressure", 1e5},    UnitDef{"N", "force", 1.0},
    UnitDef{"kN", "force", 1e3},        UnitDef{"Hz", "frequency", 1.0},
    UnitDef{"kHz", "frequency", 1e3},   UnitDef{"kg", "mass", 1.0},
    UnitDef{"g", "mass", 1e-3},         UnitDef{"N/m", "stiffness", 1.0},
    UnitDef{"N/mm", "stiffness", 1e3},  UnitDef{"N*s/m", "damping", 1.0},
    UnitDef{"N*s/mm", "damping", 1e3},  UnitDef{"N*s^2/m", "inertance", 1.0},
    UnitDef{"N*s^2/mm", "inertance", 1e3}, UnitDef{"N/m^3", "cubic stiffness", 1.0},
    UnitDef{"N/mm^3", "cubic stiffness", 1e9}, UnitDef{"rad/s", "angular velocity", 1.0},
    UnitDef{"deg/s", "angular velocity", kDeg}, UnitDef{"m/s", "velocity", 1.0},
    UnitDef{"mm/s", "velocity", 1e-3},  UnitDef{"N*m", "torque", 1.0},
    UnitDef{"N*mm", "torque", 1e-3},    UnitDef{"kg*m^2", "moment of inertia", 1.0},
    UnitDef{"g*cm^2", "moment of inertia", 1e-7}, UnitDef{"m^3", "volume", 1.0},
    UnitDef{"dm^3", "volume", 1e-3},    UnitDef{"cm^3", "volume", 1e-6},
    UnitDef{"l", "volume", 1e-3},       UnitDef{"K", "temperature", 1.0},
    UnitDef{"N*m/rad", "rotational stiffness", 1.0},
    UnitDef{"N*m*s/rad", "rotational damping", 1.0},
    UnitDef{"m^3/(s*Pa)", "sonic conductance", 1.0},
    UnitDef{"dm^3/(s*bar)", "sonic conductance", 1e-8},
    UnitDef{"kg/m^3", "density", 1.0},  UnitDef{"J/(kg*K)", "gas constant", 1.0},
    UnitDef{"%", "dimensionless", 0.01}, UnitDef{"", "dimensionless", 1.0},
};

const UnitDef* find_unit(std::string_view u) {
  for (const auto& d : kUnits)
    if (d.name == u) return &d;
  return nullptr;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

bool known_unit(std::string_view unit) { return find_unit(unit) != nullptr; }

std::optional<Quantity> parse_quantity(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr == first) {
    // from_chars does not accept "inf"/"nan" spelled in YAML style
    if (text == ".inf" || text == "inf") return Quantity{HUGE_VAL, ""};
    if (text == "-.inf" || text == "-inf") return Quantity{-HUGE_VAL, ""};
    return std::nullopt;
  }
  // "1e" would leave 'e' as a unit; from_chars already consumed valid exponents.
  return Quantity{v, std::string(trim(std::string_view(ptr, static_cast<std::size_t>(last - ptr))))};
}

std::optional<double> convert_to(std::string_view text, std::string_view target_unit, std::string& why) {
  auto q = parse_quantity(text);
  if (!q) {
    why = "expected a number";
    if (!target_unit.empty()) why += " in " + std::string(target_unit);
    return std::nullopt;
  }
  if (q->unit.empty() || q->unit == target_unit) return q->value;
  const UnitDef* from = find_unit(q->unit);
  const UnitDef* to = find_unit(target_unit);
  if (from == nullptr) {
    why = "unknown unit '" + q->unit + "'";
    if (to != nullptr) why += "; expected a " + std::string(to->dimension) + " such as " + std::string(target_unit);
    return std::nullopt;
  }
  if (to == nullptr || from->dimension != to->dimension) {
    why = "unit '" + q->unit + "' (" + std::string(from->dimension) + ") does not convert to '" +
          std::string(target_unit) + "'" + (to ? " (" + std::string(to->dimension) + ")" : std::string());
    return std::nullopt;
  }
  return q->value * from->scale / to->scale;
}

std::optional<std::int64_t> parse_duration_ns(std::string_view text, std::string& why) {
  text = trim(text);
  std::size_t i = 0;
  bool neg = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) neg = text[i++] == '-';
  i128 mant = 0;
  int frac_digits = 0;
  bool digits = false, dot = false;
  for (; i < text.size(); ++i) {
    char c = text[i];
    if (c >= '0' && c <= '9') {
      digits = true;
      if (mant > (static_cast<i128>(1) << 100)) {
        why = "duration too large";
        return std::nullopt;
      }
      mant = mant * 10 + (c - '0');
      if (dot) ++frac_digits;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (!digits) {
    why = "expected a duration such as 1ms, 0.5s or 250us";
    return std::nullopt;
  }
  // an exponent, as real parameters accept it: "1e-3s", "2.5E2ms" (exact: it moves the point)
  if (i + 1 < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    bool eneg = false;
    if (j < text.size() && (text[j] == '-' || text[j] == '+')) eneg = text[j++] == '-';
    int e = 0;
    const std::size_t first = j;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9' && e < 1000) e = e * 10 + (text[j++] - '0');
    if (j > first) {
      if (e > 40) {
        why = eneg ? "'" + std::string(text) + "' is not a whole number of nanoseconds" : "duration too large";
        return std::nullopt;
      }
      frac_digits += eneg ? e : -e;
      for (; frac_digits < 0; ++frac_digits) {
        if (mant > (static_cast<i128>(1) << 100)) {
          why = "duration too large";
          return std::nullopt;
        }
        mant *= 10;
      }
      i = j;
    }
  }
  std::string_view unit = trim(text.substr(i));
  i128 ns_per_unit = 0;
  if (unit.empty() || unit == "s") ns_per_unit = 1000000000;
  else if (unit == "ms") ns_per_unit = 1000000;
  else if (unit == "us") ns_per_unit = 1000;
  else if (unit == "ns") ns_per_unit = 1;
  else if (unit == "min") ns_per_unit = 60000000000LL;
  else {
    why = "unknown time unit '" + std::string(unit) + "'; use s, ms, us, ns or min";
    return std::nullopt;
  }
  i128 num = mant * ns_per_unit;
  if (frac_digits > 36) {
    if (num != 0) {
      why = "'" + std::string(text) + "' is not a whole number of nanoseconds";
      return std::nullopt;
    }
    frac_digits = 0;
  }
  i128 den = 1;
  for (int k = 0; k < frac_digits; ++k) den *= 10;
  if (num % den != 0) {
    why = "'" + std::string(text) + "' is not a whole number of nanoseconds";
    return std::nullopt;
  }
  i128 ns = num / den;
  if (ns > INT64_MAX) {
    why = "duration too large";
    return std::nullopt;
  }
  return static_cast<std::int64_t>(neg ? -ns : ns);
}

std::string format_duration(std::int64_t ns) {
  if (ns != 0 && ns % 1000000000 == 0) return std::to_string(ns / 1000000000) + " s";
  if (ns != 0 && ns % 1000000 == 0) return std::to_string(ns / 1000000) + " ms";
  if (ns != 0 && ns % 1000 == 0) return std::to_string(ns / 1000) + " us";
  return std::to_string(ns) + " ns";
}

std::string format_seconds(std::int64_t ns) {
  const bool neg = ns < 0;
  std::uint64_t a = neg ? static_cast<std::uint64_t>(-(ns + 1)) + 1 : static_cast<std::uint64_t>(ns);
  std::string s = std::to_string(a / 1000000000u);
  std::uint64_t frac = a % 1000000000u;
  if (frac != 0) {
    char buf[10];
    for (int k = 8; k >= 0; --k) {
      buf[k] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    int len = 9;
    while (len > 0 && buf[len - 1] == '0') --len;
    s += '.';
    s.append(buf, static_cast<std::size_t>(len));
  }
  return neg ? "-" + s : s;
}

}  // namespace pneuma
