#include "pneuma/base/json.hpp"

#include <stdexcept>

#include "pneuma/base/text.hpp"

namespace pneuma {

namespace {
struct Refused {
  std::string why;
};
}  // namespace

Json parse_json(std::string_view text, const JsonLimits& limits, const std::string& what) {
  if (text.size() > limits.bytes)
    throw std::runtime_error(what + " is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                             std::to_string(limits.bytes));
  std::size_t values = 0;
  // nlohmann's parser keeps its own stack (it does not recurse); the callback stops it
  // before a deeper or larger document than the limits is built.
  const Json::parser_callback_t bound = [&](int depth, Json::parse_event_t event, Json&) {
    const bool opens = event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start;
    if (opens && static_cast<std::size_t>(depth) >= limits.depth)
      throw Refused{what + " nests deeper than " + std::to_string(limits.depth) + " levels"};
    if ((opens || event == Json::parse_event_t::value) && ++values > limits.values)
      throw Refused{what + " has more than " + std::to_string(limits.values) + " values"};
    return true;
  };
  try {
    return Json::parse(text.begin(), text.end(), bound);
  } catch (const Refused& r) {
    throw std::runtime_error(r.why);
  } catch (const Json::parse_error& e) {
    // the library's text is "[json.exception.parse_error.N] parse error at line L, column C: WHY"
    std::string why = e.what();
    if (const auto colon = why.find(": "); colon != std::string::npos) why.erase(0, colon + 2);
    throw std::runtime_error(what + " is not JSON: byte " + std::to_string(e.byte) + ": " + why);
  } catch (const Json::exception& e) {
    // a number past a double's range ("1e999": out_of_range.406), or another of the library's
    // refusals: never a std::logic_error out of a reader of untrusted text
    std::string why = e.what();
    if (const auto close = why.find("] "); close != std::string::npos) why.erase(0, close + 2);
    throw std::runtime_error(what + " is not JSON pneuma reads: " + why);
  }
}

std::string json_text(const Json& j, int indent) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

Json yaml_to_json(const YNode& n) {
  switch (n.type) {
    case YNode::Type::null: return nullptr;
    case YNode::Type::scalar: return n.scalar;
    case YNode::Type::sequence: {
      Json a = Json::array();
      for (const auto& e : n.seq) a.push_back(yaml_to_json(e));
      return a;
    }
    case YNode::Type::map: {
      Json o = Json::object();
      for (const auto& [k, v] : n.map) o[k.scalar] = yaml_to_json(v);
      return o;
    }
  }
  return nullptr;
}

YNode json_to_yaml(const Json& j, const Location& where) {
  YNode n;
  n.loc = where;
  if (j.is_null()) return n;
  if (j.is_array()) {
    n.type = YNode::Type::sequence;
    for (const auto& e : j) n.seq.push_back(json_to_yaml(e, where));
    return n;
  }
  if (j.is_object()) {
    n.type = YNode::Type::map;
    for (const auto& [k, v] : j.items()) {
      YNode key;
      key.type = YNode::Type::scalar;
      key.scalar = k;
      key.loc = where;
      n.map.emplace_back(std::move(key), json_to_yaml(v, where));
    }
    return n;
  }
  n.type = YNode::Type::scalar;
  if (j.is_string()) n.scalar = j.get<std::string>();
  else if (j.is_boolean()) n.scalar = j.get<bool>() ? "true" : "false";
  else if (j.is_number_integer()) n.scalar = j.dump();
  else n.scalar = format_shortest(j.get<double>());
  return n;
}

}  // namespace pneuma
