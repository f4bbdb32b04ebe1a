// Fuzz target: units, quantities and durations (core/base: units.cpp, port_units.cpp,
// durations.cpp). An input is one or two lines, A and B: A is parsed as a unit, a
// quantity, a duration and a port's unit list; A is converted to B; A's and B's port units
// are compared. Besides crashes and undefined behaviour, the harness checks what must hold
// whatever the text: a failure says why, a duration reads back from both of its printed
// forms, and a duration is the same number of seconds as the unit converter makes of it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "pneuma/base/units.hpp"

namespace {

using pneuma::fuzz::finding;

void check_duration(std::string_view a) {
  std::string why;
  const auto ns = pneuma::parse_duration_ns(a, why);
  if (!ns) {
    if (why.empty()) finding("parse_duration_ns('" + std::string(a) + "') failed without a reason");
    return;
  }
  for (const std::string& printed : {pneuma::format_seconds(*ns), pneuma::format_duration(*ns)}) {
    std::string w;
    const auto back = pneuma::parse_duration_ns(printed, w);
    if (!back || *back != *ns)
      finding("duration '" + std::string(a) + "' = " + std::to_string(*ns) + " ns prints as '" + printed +
              "', which reads back as " + (back ? std::to_string(*back) + " ns" : "an error: " + w));
  }
  // the unit converter agrees on what the text means (to its double precision)
  std::string cw;
  const auto s = pneuma::convert_to(a, "s", cw);
  const double expect = static_cast<double>(*ns) * 1e-9;
  if (!s || std::abs(*s - expect) > 1e-9 * std::abs(expect) + 1e-18)
    finding("'" + std::string(a) + "' is " + std::to_string(*ns) + " ns as a duration but " +
            (s ? std::to_string(*s) + " s" : "an error (" + cw + ")") + " as a quantity");
}

void check_unit(std::string_view a) {
  std::string why;
  const auto u = pneuma::parse_unit(a, why);
  if (!u) {
    if (why.empty()) finding("parse_unit('" + std::string(a) + "') failed without a reason");
    return;
  }
  if (pneuma::describe_dimension(u->dim).empty()) finding("a dimension without a description");
  if (!pneuma::same_unit(*u, *u) && std::isfinite(pneuma::unit_ratio(*u, *u)))
    finding("unit '" + std::string(a) + "' is not the same unit as itself");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = in.find('\n');
  const std::string_view a = in.substr(0, nl);
  const std::string_view b = nl == std::string_view::npos ? std::string_view() : in.substr(nl + 1);

  check_unit(a);
  check_unit(b);
  check_duration(a);
  (void)pneuma::parse_quantity(a);
  (void)pneuma::known_unit(a);
  std::string why;
  if (!pneuma::convert_to(a, b, why) && why.empty())
    finding("convert_to('" + std::string(a) + "', '" + std::string(b) + "') failed without a reason");

  const bool a_ok = pneuma::check_port_unit(a, 6, why), b_ok = pneuma::check_port_unit(b, 6, why);
  for (std::uint32_t n : {1u, 2u, 3u})
    if (std::string w; !pneuma::check_port_unit(a, n, w) && w.empty()) finding("check_port_unit failed without a reason");
  for (std::uint32_t i = 0; i < 6; ++i) (void)pneuma::element_unit(a, 6, i);
  if (a_ok && b_ok) {  // as the graph compares ports whose units were checked
    (void)pneuma::unit_conflict(a, 6, -1, b, 6);
    (void)pneuma::unit_conflict(a, 6, 4, b, 1);
    (void)pneuma::unit_conflict(b, 6, 0, a, 6);
  }
  return 0;
}
