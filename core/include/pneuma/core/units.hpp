// Quantities with units in graph files: "1ms", "100mm", "10N/mm", "4bar", "20deg".
// A block declares the canonical unit of each parameter; a value is converted to it
// when the dimensions agree and refused, naming both units, when they do not.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pneuma {

struct Quantity {
  double value = 0.0;
  std::string unit;  ///< as written, "" when none
};

/// Splits "12.5mm" into 12.5 and "mm"; nullopt when the text does not start with a number.
std::optional<Quantity> parse_quantity(std::string_view text);

/// Converts `text` to `target_unit`. On failure returns nullopt and sets `why`.
std::optional<double> convert_to(std::string_view text, std::string_view target_unit, std::string& why);

/// True when `unit` is one the framework can convert.
bool known_unit(std::string_view unit);

/// A duration as an exact integer count of nanoseconds: "1ms", "0.001", "20s", "250us".
/// A bare number is seconds. Fails (nullopt, `why` set) on sub-nanosecond precision.
std::optional<std::int64_t> parse_duration_ns(std::string_view text, std::string& why);

/// "1 ms", "20 s", "250 us" for a nanosecond count.
std::string format_duration(std::int64_t ns);

/// Seconds with up to nine decimals, exact, trailing zeros trimmed: "0.001", "12".
std::string format_seconds(std::int64_t ns);

}  // namespace pneuma
