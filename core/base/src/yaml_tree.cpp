#include "pneuma/base/yaml_tree.hpp"

#include <yaml.h>

#include <sstream>
#include <unordered_map>

#include "pneuma/base/files.hpp"

namespace pneuma {

YNode::YNode() = default;
YNode::YNode(Type t) : type(t) {}
YNode::YNode(const YNode&) = default;
YNode::YNode(YNode&&) noexcept = default;
YNode& YNode::operator=(const YNode&) = default;
YNode& YNode::operator=(YNode&&) noexcept = default;
YNode::~YNode() = default;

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

// Thrown by the builder when a document passes a limit or aliases its own ancestor.
struct Refused {
  yaml_mark_t mark;
  std::string what;
};

std::string count_text(std::size_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// What yaml-cpp and YAML 1.2's core schema read as null.
bool null_text(std::string_view v) { return v.empty() || v == "~" || v == "null" || v == "Null" || v == "NULL"; }

// Builds the tree from libyaml's events (libyaml: a C parser some ten times faster than
// yaml-cpp's scanner, which alone took over a second for 100 000 blocks). An alias is a
// copy of its anchor's node: the copies, and the anchors kept to copy from, are counted
// against the alias limit before they are made, so that a few hundred bytes of nested
// aliases (a "billion laughs") are refused instead of expanded. Nesting is bounded too:
// the tree is freed recursively.
class TreeBuilder {
 public:
  static constexpr std::size_t kMaxDepth = 256;
  static constexpr std::size_t kIndexFrom = 16;  // maps this long find duplicate keys through a hash index

  TreeBuilder(const std::string& file, Diagnostics& diags, int line_offset, int col_offset, const YamlLimits& limits)
      : name_(file), diags_(diags), line_offset_(line_offset), col_offset_(col_offset), limits_(limits) {}

  Location loc_of(const yaml_mark_t& m) const {
    return {name_, static_cast<int>(m.line) + 1 + line_offset_,
            static_cast<int>(m.column) + 1 + (m.line == 0 ? col_offset_ : 0)};
  }
  YNode take_root() { return std::move(root_); }
  bool done() const { return done_; }

  void event(const yaml_event_t& e) {
    switch (e.type) {
      case YAML_SCALAR_EVENT: scalar(e); break;
      case YAML_ALIAS_EVENT: alias(e); break;
      case YAML_SEQUENCE_START_EVENT: open(YNode::Type::sequence, e.data.sequence_start.anchor, e.start_mark); break;
      case YAML_MAPPING_START_EVENT: open(YNode::Type::map, e.data.mapping_start.anchor, e.start_mark); break;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: close(); break;
      case YAML_DOCUMENT_END_EVENT: done_ = true; break;  // the first document only, as yaml-cpp's Load
      default: break;
    }
  }

 private:
  struct Frame {
    YNode node;
    std::string anchor;
    std::size_t nodes_before = 0;
    std::string parent_key;  // the key this node is the value of (duplicate-key messages)
    bool have_key = false, skip_value = false;
    YNode key;
    std::unordered_map<std::string, int> index;  // long maps: key → line of its first use
    yaml_mark_t mark{};
  };
  struct Anchor {
    bool ready = false;
    YNode node;
    std::size_t nodes = 0;
  };

  // Every node made counts against limits_.nodes; copies made for aliases, and the
  // anchors kept to copy from, also against limits_.alias_nodes.
  void charge(std::size_t n, const yaml_mark_t& m) {
    nodes_ += n;
    if (nodes_ > limits_.nodes)
      throw Refused{m, "the document has more than " + count_text(limits_.nodes) +
                           " YAML nodes (aliases expanded); split it or use includes"};
  }
  void charge_alias(std::size_t n, const yaml_mark_t& m) {
    alias_nodes_ += n;
    if (alias_nodes_ > limits_.alias_nodes)
      throw Refused{m, "aliases expand to more than " + count_text(limits_.alias_nodes) +
                           " YAML nodes (nested anchors and aliases: an alias bomb?); write the values out or use "
                           "includes"};
  }
  void keep_anchor(const std::string& anchor, const YNode& n, std::size_t nodes, const yaml_mark_t& m) {
    if (anchor.empty()) return;
    charge_alias(nodes, m);
    anchors_[anchor] = {true, n, nodes};
  }
  static std::string text(const yaml_char_t* s) { return s ? reinterpret_cast<const char*>(s) : ""; }

  void scalar(const yaml_event_t& e) {
    const auto& sc = e.data.scalar;
    const std::string_view v(reinterpret_cast<const char*>(sc.value), sc.length);
    YNode n;
    n.loc = loc_of(e.start_mark);
    if (sc.style == YAML_PLAIN_SCALAR_STYLE && sc.tag == nullptr && null_text(v)) {
      n.type = YNode::Type::null;
    } else {
      n.type = YNode::Type::scalar;
      n.scalar = std::string(v);
      n.quoted = sc.style != YAML_PLAIN_SCALAR_STYLE;  // quoted, literal or folded
    }
    charge(1, e.start_mark);
    keep_anchor(text(sc.anchor), n, 1, e.start_mark);
    place(std::move(n));
  }
  void alias(const yaml_event_t& e) {
    const std::string name = text(e.data.alias.anchor);
    const auto it = anchors_.find(name);
    if (it == anchors_.end()) throw Refused{e.start_mark, "the alias *" + name + " names no anchor (&" + name + ") before it"};
    if (!it->second.ready)
      throw Refused{e.start_mark, "the alias *" + name + " refers to a node that contains it (a recursive structure)"};
    charge_alias(it->second.nodes, e.start_mark);  // before the copy is made
    charge(it->second.nodes, e.start_mark);
    place(YNode(it->second.node));
  }
  void open(YNode::Type type, const yaml_char_t* anchor, const yaml_mark_t& m) {
    charge(1, m);
    if (stack_.size() >= kMaxDepth) throw Refused{m, "the document nests deeper than " + std::to_string(kMaxDepth) + " levels"};
    Frame f;
    f.node.type = type;
    f.node.loc = loc_of(m);
    f.anchor = text(anchor);
    f.nodes_before = nodes_ - 1;
    f.mark = m;
    if (!stack_.empty()) {
      const Frame& p = stack_.back();
      f.parent_key = p.node.is_map() ? (p.have_key ? p.key.scalar : std::string()) : p.parent_key;
    }
    if (!f.anchor.empty()) anchors_[f.anchor] = {};  // not ready: an alias to it from inside is refused
    stack_.push_back(std::move(f));
  }
  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    keep_anchor(f.anchor, f.node, nodes_ - f.nodes_before, f.mark);
    place(std::move(f.node));
  }
  // Line of the first use of `key` in the map being built, or 0.
  static int first_use(Frame& p, const std::string& key) {
    if (p.node.map.size() < kIndexFrom) {
      for (const auto& [k, v] : p.node.map)
        if (k.scalar == key) return k.loc.line;
      return 0;
    }
    if (p.index.empty())
      for (const auto& [k, v] : p.node.map) p.index.emplace(k.scalar, k.loc.line);
    const auto it = p.index.find(key);
    return it == p.index.end() ? 0 : it->second;
  }
  void duplicate(const Frame& p, const YNode& k, int first) {
    const std::string line = std::to_string(first);
    const std::string& parent = p.parent_key;
    if (parent == "inputs")
      diags_.error(k.loc, "input '" + k.scalar + "' has two sources (the first at line " + line +
                              "); an input takes exactly one");
    else if (parent == "blocks")
      diags_.error(k.loc, "duplicate block name '" + k.scalar + "' (first defined at line " + line +
                              "); block names must be unique");
    else
      diags_.error(k.loc, "duplicate key '" + k.scalar + "' (first given at line " + line + "); each key may appear once");
  }
  void place(YNode n) {
    if (stack_.empty()) {
      root_ = std::move(n);
      return;
    }
    Frame& p = stack_.back();
    if (p.node.is_seq()) {
      p.node.seq.push_back(std::move(n));
      return;
    }
    if (!p.have_key) {
      p.have_key = true;
      p.skip_value = false;
      if (!n.is_scalar()) {
        diags_.error(n.loc, "map keys must be plain names, found " + std::string(n.type_name()));
        p.skip_value = true;
      } else if (const int first = first_use(p, n.scalar); first != 0) {
        duplicate(p, n, first);
        p.skip_value = true;
      }
      p.key = std::move(n);
      return;
    }
    p.have_key = false;
    if (p.skip_value) return;
    p.node.map.emplace_back(std::move(p.key), std::move(n));
    p.key = YNode{};
    if (!p.index.empty()) p.index.emplace(p.node.map.back().first.scalar, p.node.map.back().first.loc.line);
  }

  FileName name_;  // one string for every node's Location
  Diagnostics& diags_;
  int line_offset_, col_offset_;
  YamlLimits limits_;
  std::vector<Frame> stack_;
  std::unordered_map<std::string, Anchor> anchors_;
  std::size_t nodes_ = 0, alias_nodes_ = 0;
  YNode root_;
  bool done_ = false;
};

struct Parser {
  yaml_parser_t p;
  Parser() { yaml_parser_initialize(&p); }
  ~Parser() { yaml_parser_delete(&p); }
};

struct Event {
  yaml_event_t e{};
  ~Event() { yaml_event_delete(&e); }
};

}  // namespace

YNode parse_yaml(const std::string& text, const std::string& file, Diagnostics& diags, int line_offset,
                 int col_offset, const YamlLimits& limits) {
  YNode none;
  none.loc = {file, 1, 1};
  if (text.size() > kMaxYamlBytes) {
    diags.error(none.loc, "the text is larger than the limit of " + std::to_string(kMaxYamlBytes >> 20) + " MiB");
    return none;
  }
  TreeBuilder b(file, diags, line_offset, col_offset, limits);
  Parser parser;
  yaml_parser_set_input_string(&parser.p, reinterpret_cast<const unsigned char*>(text.data()), text.size());
  try {
    while (!b.done()) {
      Event ev;
      if (!yaml_parser_parse(&parser.p, &ev.e)) {
        const auto& p = parser.p;
        std::string what = std::string("malformed YAML: ") + (p.problem ? p.problem : "syntax error");
        if (p.context)
          what += " (" + std::string(p.context) + " at line " + std::to_string(p.context_mark.line + 1) + ", column " +
                  std::to_string(p.context_mark.column + 1) + ")";
        diags.error(b.loc_of(p.problem_mark), what);
        return none;
      }
      if (ev.e.type == YAML_STREAM_END_EVENT) break;
      b.event(ev.e);
    }
  } catch (const Refused& r) {
    diags.error(b.loc_of(r.mark), r.what);
    return none;
  }
  YNode out = b.take_root();
  if (out.loc.line == 0) out.loc = {file, 1, 1};
  return out;
}

YNode load_yaml_file(const std::string& path, Diagnostics& diags, const Location& from) {
  std::string text;
  try {
    text = read_regular_file(path, kMaxYamlBytes, "graph file");
  } catch (const std::exception& e) {
    diags.error(from, e.what());
    YNode none;
    none.loc = from;
    return none;
  }
  return parse_yaml(text, path, diags);
}

// Key by key through an index of `base`, so that merging maps of n blocks is linear.
void merge_into(YNode& base, const YNode& over) {
  if (!(over.is_map() && base.is_map())) {
    base = over;
    return;
  }
  std::unordered_map<std::string_view, std::size_t> index;
  index.reserve(base.map.size());
  for (std::size_t i = 0; i < base.map.size(); ++i) index.emplace(base.map[i].first.scalar, i);
  std::vector<char> erased(base.map.size(), 0);
  std::vector<std::pair<YNode, YNode>> added;
  for (const auto& [k, v] : over.map) {
    const auto it = index.find(k.scalar);
    if (v.is_null()) {
      if (it != index.end() && it->second < erased.size()) erased[it->second] = 1;
      continue;
    }
    if (it != index.end() && it->second < erased.size() && !erased[it->second]) {
      merge_into(base.map[it->second].second, v);
    } else {
      added.emplace_back(k, v);
    }
  }
  std::size_t w = 0;
  for (std::size_t r = 0; r < base.map.size(); ++r)
    if (!erased[r]) {
      if (w != r) base.map[w] = std::move(base.map[r]);
      ++w;
    }
  base.map.resize(w);
  for (auto& kv : added) base.map.push_back(std::move(kv));
}

}  // namespace pneuma
