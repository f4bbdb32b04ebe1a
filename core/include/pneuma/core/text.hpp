// The small text helpers every part of pneuma shares, so that a list, a number or a CSV
// field reads the same in an error message, a report and a file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pneuma {

/// "a, b, c" (or with another separator); "" for an empty list.
std::string join(const std::vector<std::string>& items, std::string_view separator = ", ");

/// `v` with `digits` significant digits (printf's %g: "0.001", "1e+06", "12.5");
/// non-finite values as "nan", "inf", "-inf".
std::string format_number(double v, int digits = 6);

/// The shortest text that reads back to the same double (std::to_chars), "nan", "inf",
/// "-inf" for the non-finite ones.
std::string format_shortest(double v);

/// A CSV field as RFC 4180 writes it: in double quotes, with every quote doubled, when it
/// holds a comma, a quote, a line break or leading or trailing blanks, or when `always`.
std::string csv_field(std::string_view text, bool always = false);

}  // namespace pneuma
