// Small text helpers shared by core's sources (not part of the API).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace pneuma::detail {

/// Without leading and trailing blanks (spaces and tabs).
inline std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// A number as an ostream with precision 12 prints it ("0.1", "1e-09", "inf"), without
/// building an ostream per value.
inline std::string format_g12(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

}  // namespace pneuma::detail
