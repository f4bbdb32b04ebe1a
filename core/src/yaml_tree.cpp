#include "pneuma/core/yaml_tree.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace pneuma {

const YNode* YNode::find(std::string_view key) const {
  for (const auto& [k, v] : map)
    if (k.scalar == key) return &v;
  return nullptr;
}

YNode* YNode::find(std::string_view key) {
  for (auto& [k, v] : map)
    if (k.scalar == key) return &v;
  return nullptr;
}

YNode& YNode::at_or_insert(std::string_view key, const Location& where) {
  if (type != Type::map) {
    type = Type::map;
    map.clear();
  }
  if (YNode* v = find(key)) return *v;
  YNode k;
  k.type = Type::scalar;
  k.scalar = std::string(key);
  k.loc = where;
  YNode v;
  v.loc = where;
  map.emplace_back(std::move(k), std::move(v));
  return map.back().second;
}

void YNode::erase(std::string_view key) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->first.scalar == key) {
      map.erase(it);
      return;
    }
}

const char* YNode::type_name() const {
  switch (type) {
    case Type::null: return "nothing";
    case Type::scalar: return "a scalar";
    case Type::sequence: return "a list";
    case Type::map: return "a map";
  }
  return "?";
}

namespace {

struct Converter {
  const std::string& file;
  Diagnostics& diags;
  int line_offset;
  int col_offset;

  Location loc_of(const YAML::Mark& m) const {
    if (m.is_null()) return {file, 0, 0};
    return {file, m.line + 1 + line_offset, m.column + 1 + (m.line == 0 ? col_offset : 0)};
  }

  YNode convert(const YAML::Node& n, const std::string& parent_key = {}) {
    YNode out;
    out.loc = loc_of(n.Mark());
    switch (n.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        out.type = YNode::Type::null;
        break;
      case YAML::NodeType::Scalar:
        out.type = YNode::Type::scalar;
        out.scalar = n.Scalar();
        out.quoted = n.Tag() == "!";
        break;
      case YAML::NodeType::Sequence:
        out.type = YNode::Type::sequence;
        for (const auto& e : n) out.seq.push_back(convert(e, parent_key));
        break;
      case YAML::NodeType::Map:
        out.type = YNode::Type::map;
        for (auto it = n.begin(); it != n.end(); ++it) {
          YNode key = convert(it->first);
          if (!key.is_scalar()) {
            diags.error(key.loc, "map keys must be plain names, found " + std::string(key.type_name()));
            continue;
          }
          if (const YNode* prev = out.find(key.scalar)) {
            (void)prev;
            Location first;
            for (const auto& [k, v] : out.map)
              if (k.scalar == key.scalar) first = k.loc;
            if (parent_key == "inputs")
              diags.error(key.loc, "input '" + key.scalar + "' has two sources (the first at line " +
                                       std::to_string(first.line) + "); an input takes exactly one");
            else if (parent_key == "blocks")
              diags.error(key.loc, "duplicate block name '" + key.scalar + "' (first defined at line " +
                                       std::to_string(first.line) + "); block names must be unique");
            else
              diags.error(key.loc, "duplicate key '" + key.scalar + "' (first given at line " +
                                       std::to_string(first.line) + "); each key may appear once");
            continue;
          }
          YNode value = convert(it->second, key.scalar);
          if (value.loc.line == 0) value.loc = key.loc;
          out.map.emplace_back(std::move(key), std::move(value));
        }
        break;
    }
    return out;
  }
};

}  // namespace

YNode parse_yaml(const std::string& text, const std::string& file, Diagnostics& diags, int line_offset,
                 int col_offset) {
  try {
    YAML::Node root = YAML::Load(text);
    Converter c{file, diags, line_offset, col_offset};
    YNode out = c.convert(root);
    if (out.loc.line == 0) out.loc = {file, 1, 1};
    return out;
  } catch (const YAML::ParserException& e) {
    Converter c{file, diags, line_offset, col_offset};
    diags.error(c.loc_of(e.mark), "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    Converter c{file, diags, line_offset, col_offset};
    diags.error(c.loc_of(e.mark), std::string("malformed YAML: ") + e.what());
  }
  YNode none;
  none.loc = {file, 1, 1};
  return none;
}

YNode load_yaml_file(const std::string& path, Diagnostics& diags, const Location& from) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.error(from, "cannot read graph file '" + path + "'");
    YNode none;
    none.loc = from;
    return none;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_yaml(ss.str(), path, diags);
}

void merge_into(YNode& base, const YNode& over) {
  if (over.is_map() && base.is_map()) {
    for (const auto& [k, v] : over.map) {
      if (v.is_null()) {
        base.erase(k.scalar);
        continue;
      }
      if (YNode* b = base.find(k.scalar)) {
        merge_into(*b, v);
      } else {
        base.map.emplace_back(k, v);
      }
    }
    return;
  }
  base = over;
}

}  // namespace pneuma
