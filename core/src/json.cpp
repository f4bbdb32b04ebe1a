#include "pneuma/core/json.hpp"

#include "pneuma/core/text.hpp"

namespace pneuma {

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
