// JSON through nlohmann-json (Debian's nlohmann-json3-dev): the run statistics, the
// control socket's requests and answers, `pneuma status --json`, `pneuma blocks --json`,
// identify's summary.json. Strings are escaped and numbers written in the shortest form
// that reads back to the same double by the library, never by hand.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "pneuma/core/yaml_tree.hpp"

namespace pneuma {

using Json = nlohmann::ordered_json;  // keys in the order written: schedule order, file order

/// `j` as text (`indent` < 0: one line). Bytes that are not UTF-8 (a file name, say)
/// become U+FFFD instead of an exception.
std::string json_text(const Json& j, int indent = -1);

/// A YAML value as JSON: scalars as strings exactly as written ("10N/mm", "2", "true"),
/// sequences as arrays, maps as objects, null as null.
Json yaml_to_json(const YNode& n);

/// JSON as a YAML value (a parameter of a swap or a set): strings, numbers (shortest form)
/// and booleans as scalars, arrays as sequences, objects as maps, null as null, every node
/// at `where`.
YNode json_to_yaml(const Json& j, const Location& where);

}  // namespace pneuma
