// A YAML document as a tree that remembers, for every node, the file, line and column
// it came from, so that errors found after includes, overrides and --set still point
// at the text the user wrote. yaml-cpp accepts duplicate keys; the conversion rejects
// them. The tree is built from the parser's events, with limits that keep a hostile
// file from taking the machine: the size of a file, the number of nodes after aliases
// are expanded, and the nodes that aliases (and the anchors they copy) may add.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pneuma/base/diagnostics.hpp"

namespace pneuma {

struct YNode {
  enum class Type { null, scalar, sequence, map };
  Type type = Type::null;
  std::string scalar;  ///< for scalars (and map keys)
  bool quoted = false;  ///< scalar was written in quotes
  std::vector<YNode> seq;
  std::vector<std::pair<YNode, YNode>> map;  ///< key (scalar) and value, in file order
  Location loc;

  // Declared here and defaulted in yaml_tree.cpp: a node holds pairs of nodes, and clang
  // (with libstdc++) checks std::pair<YNode, YNode>'s constructors against YNode's special
  // members while YNode is still incomplete when they are implicit.
  YNode();
  explicit YNode(Type t);
  YNode(const YNode&);
  YNode(YNode&&) noexcept;
  YNode& operator=(const YNode&);
  YNode& operator=(YNode&&) noexcept;
  ~YNode();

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

/// Limits of one document (a graph file, an include, a --set value). 2 million nodes
/// hold about 160 000 blocks (a block of a generated chain is 12 nodes) in about 300 MB.
inline constexpr std::uint64_t kMaxYamlBytes = 32u << 20;     ///< 32 MiB of text
inline constexpr std::size_t kMaxYamlNodes = 2'000'000;       ///< nodes, aliases expanded
inline constexpr std::size_t kMaxYamlAliasNodes = 250'000;    ///< nodes made by aliases and anchors

struct YamlLimits {
  std::size_t nodes = kMaxYamlNodes;
  std::size_t alias_nodes = kMaxYamlAliasNodes;
};

/// Parses YAML text; syntax errors, duplicate keys and passed limits go to `diags`.
/// The result is a null node when the text could not be parsed.
YNode parse_yaml(const std::string& text, const std::string& file, Diagnostics& diags,
                 int line_offset = 0, int col_offset = 0, const YamlLimits& limits = {});

/// Reads and parses a file; a missing or unreadable file, one that is not a regular file
/// (a directory, a FIFO, a device) or one larger than kMaxYamlBytes is an error at `from`.
YNode load_yaml_file(const std::string& path, Diagnostics& diags, const Location& from);

/// Deep merge: maps merge key by key, anything else in `over` replaces `base`; a null
/// value in `over` removes the key.
void merge_into(YNode& base, const YNode& over);

}  // namespace pneuma
