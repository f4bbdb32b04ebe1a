// A YAML document as a tree that remembers, for every node, the file, line and column
// it came from, so that errors found after includes, overrides and --set still point
// at the text the user wrote. yaml-cpp accepts duplicate keys; the conversion rejects
// them.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pneuma/core/diagnostics.hpp"

namespace pneuma {

struct YNode {
  enum class Type { null, scalar, sequence, map };
  Type type = Type::null;
  std::string scalar;  ///< for scalars (and map keys)
  bool quoted = false;  ///< scalar was written in quotes
  std::vector<YNode> seq;
  std::vector<std::pair<YNode, YNode>> map;  ///< key (scalar) and value, in file order
  Location loc;

  bool is_map() const { return type == Type::map; }
  bool is_seq() const { return type == Type::sequence; }
  bool is_scalar() const { return type == Type::scalar; }
  bool is_null() const { return type == Type::null; }
  const YNode* find(std::string_view key) const;
  YNode* find(std::string_view key);
  /// Value of `key`, created as a map (or null) entry when absent.
  YNode& at_or_insert(std::string_view key, const Location& where);
  void erase(std::string_view key);
  const char* type_name() const;
};

/// Parses YAML text; syntax errors and duplicate keys go to `diags`.
/// The result is a null node when the text could not be parsed.
YNode parse_yaml(const std::string& text, const std::string& file, Diagnostics& diags,
                 int line_offset = 0, int col_offset = 0);

/// Reads and parses a file; a missing or unreadable file is an error at `from`.
YNode load_yaml_file(const std::string& path, Diagnostics& diags, const Location& from);

/// Deep merge: maps merge key by key, anything else in `over` replaces `base`; a null
/// value in `over` removes the key.
void merge_into(YNode& base, const YNode& over);

}  // namespace pneuma
