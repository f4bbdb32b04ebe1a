#include "pneuma/core/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <unordered_map>

#include "pneuma/core/files.hpp"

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

// Thrown by the builder when a document passes a limit or aliases its own ancestor.
struct Refused {
  YAML::Mark mark;
  std::string what;
};

std::string count_text(std::size_t n) {
  std::string s = std::to_string(n);
  for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<std::size_t>(i), ",");
  return s;
}

// Builds the tree from the parser's events (no yaml-cpp node tree in between). An alias
// is a copy of its anchor's node: the copies, and the anchors kept to copy from, are
// counted against kMaxYamlAliasNodes before they are made, so that a few hundred bytes
// of nested aliases (a "billion laughs") are refused instead of expanded.
class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& file, Diagnostics& diags, int line_offset, int col_offset, const YamlLimits& limits)
      : file_(file), diags_(diags), line_offset_(line_offset), col_offset_(col_offset), limits_(limits) {}

  Location loc_of(const YAML::Mark& m) const {
    if (m.is_null()) return {file_, 0, 0};
    return {file_, m.line + 1 + line_offset_, m.column + 1 + (m.line == 0 ? col_offset_ : 0)};
  }
  YNode take_root() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    YNode n;
    n.loc = loc_of(m);
    leaf(std::move(n), anchor, m);
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor, const std::string& value) override {
    YNode n;
    n.type = YNode::Type::scalar;
    n.scalar = value;
    n.quoted = tag == "!";  // the parser's non-specific tag of a quoted scalar
    n.loc = loc_of(m);
    leaf(std::move(n), anchor, m);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    if (anchor >= anchors_.size() || !anchors_[anchor].ready)
      throw Refused{m, "an alias refers to a node that contains it (a recursive structure)"};
    const Anchor& a = anchors_[anchor];
    charge_alias(a.nodes, m);  // before the copy is made
    charge(a.nodes, m);
    place(YNode(a.node), m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(YNode::Type::sequence, anchor, m);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(YNode::Type::map, anchor, m);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    YNode node;
    YAML::anchor_t anchor = 0;
    std::size_t nodes_before = 0;
    std::string parent_key;  // the key this node is the value of (duplicate-key messages)
    bool have_key = false, skip_value = false;
    YNode key;
    std::unordered_map<std::string, int> first_line;  // maps: key → line of its first use
    YAML::Mark mark;
  };
  struct Anchor {
    bool ready = false;
    YNode node;
    std::size_t nodes = 0;
  };

  // Every node made counts against limits_.nodes; copies made for aliases, and the
  // anchors kept to copy from, also against limits_.alias_nodes.
  void charge(std::size_t n, const YAML::Mark& m) {
    nodes_ += n;
    if (nodes_ > limits_.nodes)
      throw Refused{m, "the document has more than " + count_text(limits_.nodes) +
                           " YAML nodes (aliases expanded); split it or use includes"};
  }
  void charge_alias(std::size_t n, const YAML::Mark& m) {
    alias_nodes_ += n;
    if (alias_nodes_ > limits_.alias_nodes)
      throw Refused{m, "aliases expand to more than " + count_text(limits_.alias_nodes) +
                           " YAML nodes (nested anchors and aliases: an alias bomb?); write the values out or use "
                           "includes"};
  }
  void keep_anchor(YAML::anchor_t anchor, const YNode& n, std::size_t nodes, const YAML::Mark& m) {
    if (anchor == 0) return;
    charge_alias(nodes, m);
    if (anchors_.size() <= anchor) anchors_.resize(anchor + 1);
    anchors_[anchor] = {true, n, nodes};
  }
  void leaf(YNode n, YAML::anchor_t anchor, const YAML::Mark& m) {
    charge(1, m);
    keep_anchor(anchor, n, 1, m);
    place(std::move(n), m);
  }
  void open(YNode::Type type, YAML::anchor_t anchor, const YAML::Mark& m) {
    charge(1, m);
    Frame f;
    f.node.type = type;
    f.node.loc = loc_of(m);
    f.anchor = anchor;
    f.nodes_before = nodes_ - 1;
    f.mark = m;
    if (!stack_.empty()) {
      const Frame& p = stack_.back();
      f.parent_key = p.node.is_map() ? (p.have_key ? p.key.scalar : std::string()) : p.parent_key;
    }
    if (anchor != 0 && anchors_.size() <= anchor) anchors_.resize(anchor + 1);  // not ready: aliases to it are refused
    stack_.push_back(std::move(f));
  }
  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    keep_anchor(f.anchor, f.node, nodes_ - f.nodes_before, f.mark);
    place(std::move(f.node), f.mark);
  }
  void place(YNode n, const YAML::Mark&) {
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
      } else if (auto [it, fresh] = p.first_line.emplace(n.scalar, n.loc.line); !fresh) {
        const std::string first = std::to_string(it->second);
        if (p.parent_key == "inputs")
          diags_.error(n.loc, "input '" + n.scalar + "' has two sources (the first at line " + first +
                                  "); an input takes exactly one");
        else if (p.parent_key == "blocks")
          diags_.error(n.loc, "duplicate block name '" + n.scalar + "' (first defined at line " + first +
                                  "); block names must be unique");
        else
          diags_.error(n.loc, "duplicate key '" + n.scalar + "' (first given at line " + first +
                                  "); each key may appear once");
        p.skip_value = true;
      }
      p.key = std::move(n);
      return;
    }
    p.have_key = false;
    if (p.skip_value) return;
    if (n.loc.line == 0) n.loc = p.key.loc;
    p.node.map.emplace_back(std::move(p.key), std::move(n));
    p.key = YNode{};
  }

  const std::string& file_;
  Diagnostics& diags_;
  int line_offset_, col_offset_;
  YamlLimits limits_;
  std::vector<Frame> stack_;
  std::vector<Anchor> anchors_;
  std::size_t nodes_ = 0, alias_nodes_ = 0;
  YNode root_;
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
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    parser.HandleNextDocument(b);
    YNode out = b.take_root();
    if (out.loc.line == 0) out.loc = {file, 1, 1};
    return out;
  } catch (const Refused& r) {
    diags.error(b.loc_of(r.mark), r.what);
  } catch (const YAML::ParserException& e) {
    diags.error(b.loc_of(e.mark), "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    diags.error(b.loc_of(e.mark), std::string("malformed YAML: ") + e.what());
  }
  return none;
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
