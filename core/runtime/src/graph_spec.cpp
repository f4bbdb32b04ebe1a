#include "pneuma/runtime/graph_spec.hpp"

#include "pneuma/base/files.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <functional>

#include "pneuma/base/units.hpp"

namespace pneuma {

namespace fs = std::filesystem;

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void check_keys(const YNode& map, const std::vector<std::string>& allowed, const std::string& where,
                Diagnostics& diags) {
  for (const auto& [k, v] : map.map)
    if (std::find(allowed.begin(), allowed.end(), k.scalar) == allowed.end())
      diags.error(k.loc, "unknown key '" + k.scalar + "' in " + where + "; expected one of: " + join(allowed));
}

YNode load_with_includes(const std::string& path, Diagnostics& diags, const Location& from,
                         std::vector<std::string>& stack, std::vector<std::string>& sources) {
  std::error_code ec;
  std::string canon = fs::weakly_canonical(path, ec).string();
  if (std::find(stack.begin(), stack.end(), canon) != stack.end()) {
    diags.error(from, "include cycle: '" + path + "' includes itself");
    return {};
  }
  sources.push_back(path);
  YNode root = load_yaml_file(path, diags, from);
  if (!root.is_map()) return root;
  const YNode* inc = root.find("include");
  if (inc == nullptr) return root;
  stack.push_back(canon);
  YNode base;
  base.type = YNode::Type::map;
  base.loc = root.loc;
  std::vector<const YNode*> files;
  if (inc->is_scalar()) files.push_back(inc);
  else if (inc->is_seq())
    for (const auto& e : inc->seq) files.push_back(&e);
  else
    diags.error(inc->loc, "'include' expects a file name or a list of file names");
  const fs::path dir = fs::path(path).parent_path();
  for (const YNode* f : files) {
    if (!f->is_scalar()) {
      diags.error(f->loc, "'include' entries must be file names");
      continue;
    }
    fs::path p = fs::path(f->scalar);
    if (p.is_relative()) p = dir / p;
    YNode sub = load_with_includes(p.string(), diags, f->loc, stack, sources);
    if (sub.is_map()) merge_into(base, sub);
    else if (!sub.is_null()) diags.error(f->loc, "included file '" + f->scalar + "' is not a map of graph keys");
  }
  stack.pop_back();
  root.erase("include");
  merge_into(base, root);
  return base;
}

void apply_set(YNode& root, const std::string& set, Diagnostics& diags) {
  const Location cli{"<command line>", 1, 1};
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0) {
    diags.error(cli, "--set expects KEY=VALUE (e.g. gain.k=2 or duration=5s), got '" + set + "'");
    return;
  }
  std::vector<std::string> path;
  std::string key = set.substr(0, eq);
  for (std::size_t s = 0;;) {
    std::size_t d = key.find('.', s);
    path.push_back(key.substr(s, d == std::string::npos ? std::string::npos : d - s));
    if (d == std::string::npos) break;
    s = d + 1;
  }
  if (std::any_of(path.begin(), path.end(), [](const std::string& p) { return p.empty(); })) {
    diags.error(cli, "--set '" + set + "': empty component in '" + key + "'");
    return;
  }
  if (path.front() == "include") {
    diags.error(cli, "--set '" + set + "': includes cannot be set from the command line (they are read before "
                     "--set applies); add the include to the graph file");
    return;
  }
  if (!root.is_map()) return;
  // BLOCK.PARAM=VALUE names a parameter; any other path starts at the top of the graph:
  // a key (duration=5s) or a path into one of the sections that are maps
  static const std::vector<std::string> sections = {"blocks", "log", "realtime", "roles"};
  const YNode* blocks = root.find("blocks");
  if (path.size() == 2 && blocks && blocks->is_map() && blocks->find(path[0]) != nullptr) {
    path = {"blocks", path[0], "params", path[1]};
  } else if (path.size() > 1 && std::find(sections.begin(), sections.end(), path[0]) == sections.end()) {
    std::vector<std::string> names;
    if (blocks && blocks->is_map())
      for (const auto& [k, v] : blocks->map) names.push_back(k.scalar);
    diags.error(cli, "--set '" + set + "': no block named '" + path[0] + "'" +
                         (names.empty() || names.size() > 12 ? std::string() : " (blocks: " + join(names) + ")") +
                         " and no section of that name; write BLOCK.PARAM=VALUE, a top-level KEY=VALUE (duration=5s) "
                         "or a full path into " +
                         join(sections) +
                         " (realtime.overrun=stop, log.period=2ms, "
                         "blocks.amp.period=2ms)");
    return;
  }
  YNode value = parse_yaml(set.substr(eq + 1), "<command line>", diags, 0, static_cast<int>(eq + 1));
  YNode* n = &root;
  for (const auto& p : path) n = &n->at_or_insert(p, value.loc);
  *n = std::move(value);
}

std::optional<std::int64_t> duration_value(const YNode& n, const std::string& what, Diagnostics& diags) {
  if (!n.is_scalar()) {
    diags.error(n.loc, "'" + what + "' expects a duration such as 1ms or 20s, found " + n.type_name());
    return std::nullopt;
  }
  std::string why;
  auto ns = parse_duration_ns(n.scalar, why);
  if (!ns) diags.error(n.loc, "'" + what + "': " + why);
  return ns;
}

// The block's params and inputs are moved out of the document (nothing reads them there
// again): a graph of 100 000 blocks is not copied node by node.
void read_block(const YNode& key, YNode& body, GraphSpec& g, Diagnostics& diags) {
  BlockSpec b;
  b.name = key.scalar;
  b.loc = key.loc;
  if (!is_identifier(b.name))
    diags.error(key.loc, "block name '" + b.name + "' must be an identifier (letters, digits, _)");
  if (!body.is_map()) {
    diags.error(body.loc, "block '" + b.name + "' expects a map with type, params, inputs; found " + body.type_name());
    return;
  }
  check_keys(body, {"type", "period", "offset", "params", "inputs"}, "block '" + b.name + "'", diags);
  const YNode* type = body.find("type");
  if (type == nullptr || !type->is_scalar() || type->scalar.empty()) {
    diags.error(type ? type->loc : key.loc, "block '" + b.name + "' needs 'type: LIBRARY.TYPE' (e.g. basic.gain)");
  } else {
    b.type = type->scalar;
    b.type_loc = type->loc;
    if (b.type.find('.') == std::string::npos || b.type.front() == '.' || b.type.back() == '.')
      diags.error(type->loc, "block '" + b.name + "': type '" + b.type + "' must be LIBRARY.TYPE (e.g. basic.gain)");
  }
  if (const YNode* p = body.find("period")) {
    b.period_loc = p->loc;
    if (auto ns = duration_value(*p, "period", diags)) b.period_ns = *ns;
  }
  if (const YNode* o = body.find("offset")) {
    b.offset_loc = o->loc;
    if (auto ns = duration_value(*o, "offset", diags)) b.offset_ns = *ns;
  }
  if (YNode* p = body.find("params")) {
    if (!p->is_map() && !p->is_null()) diags.error(p->loc, "block '" + b.name + "': 'params' expects a map of NAME: VALUE");
    else b.params = std::move(*p);
  }
  if (YNode* i = body.find("inputs")) {
    if (!i->is_map() && !i->is_null())
      diags.error(i->loc, "block '" + b.name + "': 'inputs' expects a map of PORT: BLOCK.PORT");
    else b.inputs = std::move(*i);
  }
  g.blocks.push_back(std::move(b));
}

void read_log(const YNode& n, GraphSpec& g, Diagnostics& diags) {
  g.log.loc = n.loc;
  if (!n.is_map()) {
    diags.error(n.loc, "'log' expects a map with signals, period, file");
    return;
  }
  check_keys(n, {"signals", "period", "file"}, "'log'", diags);
  if (const YNode* s = n.find("signals")) {
    if (s->is_scalar() && s->scalar == "all") g.log.all = true;
    else if (s->is_seq()) {
      for (const auto& e : s->seq) {
        if (e.is_scalar()) g.log.signals.emplace_back(e.scalar, e.loc);
        else diags.error(e.loc, "log signals are BLOCK.PORT names");
      }
    } else {
      diags.error(s->loc, "'signals' expects 'all' or a list of BLOCK.PORT names");
    }
  }
  if (const YNode* p = n.find("period")) {
    g.log.period_loc = p->loc;
    if (auto ns = duration_value(*p, "log period", diags)) {
      if (*ns <= 0 || *ns % g.tick_ns != 0)
        diags.error(p->loc, "log period " + format_duration(*ns) + " is not a positive whole multiple of the tick (" +
                                format_duration(g.tick_ns) + ")");
      else g.log.period_ns = *ns;
    }
  }
  if (const YNode* f = n.find("file")) {
    if (f->is_scalar()) {
      fs::path p(f->scalar);
      g.log.file = p.is_relative() && !g.dir.empty() ? (fs::path(g.dir) / p).string() : p.string();
    } else {
      diags.error(f->loc, "'file' expects a file name");
    }
  }
}

void read_roles(const YNode& n, GraphSpec& g, Diagnostics& diags) {
  g.roles_loc = n.loc;
  if (!n.is_map()) {
    diags.error(n.loc, "'roles' expects a map of ROLE: BLOCK.PORT (e.g. {force: ft.force})");
    return;
  }
  for (const auto& [k, v] : n.map) {
    if (!v.is_scalar() || v.scalar.find('.') == std::string::npos)
      diags.error(v.loc, "role '" + k.scalar + "' expects BLOCK.PORT or BLOCK.PORT[i], found " +
                             (v.is_scalar() ? "'" + v.scalar + "'" : std::string(v.type_name())));
    else
      g.roles.push_back({k.scalar, v.scalar, v.loc});
  }
}

void read_realtime(const YNode& n, GraphSpec& g, Diagnostics& diags) {
  g.realtime.loc = n.loc;
  if (!n.is_map()) {
    diags.error(n.loc, "'realtime' expects a map with overrun, max_late, priority, cpu");
    return;
  }
  check_keys(n, {"overrun", "max_late", "priority", "cpu"}, "'realtime'", diags);
  if (const YNode* o = n.find("overrun")) {
    if (o->scalar == "skip") g.realtime.overrun = Overrun::skip;
    else if (o->scalar == "catch_up") g.realtime.overrun = Overrun::catch_up;
    else if (o->scalar == "stop") g.realtime.overrun = Overrun::stop;
    else diags.error(o->loc, "'overrun' expects skip, catch_up or stop; got '" + o->scalar + "'");
  }
  if (const YNode* m = n.find("max_late"))
    if (auto ns = duration_value(*m, "max_late", diags)) g.realtime.max_late_ns = *ns;
  auto int_key = [&](const char* key, int lo, int hi, int& out) {
    const YNode* v = n.find(key);
    if (v == nullptr) return;
    int x = 0;
    auto [p, ec] = std::from_chars(v->scalar.data(), v->scalar.data() + v->scalar.size(), x);
    if (!v->is_scalar() || ec != std::errc() || p != v->scalar.data() + v->scalar.size() || x < lo || x > hi)
      diags.error(v->loc, "'" + std::string(key) + "' expects an integer in [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "]");
    else
      out = x;
  };
  int_key("priority", 1, 99, g.realtime.priority);
  int_key("cpu", -1, 1023, g.realtime.cpu);
}

void read_swaps(const YNode& n, GraphSpec& g, Diagnostics& diags) {
  if (!n.is_seq()) {
    diags.error(n.loc, "'swaps' expects a list of {at, block, type, params, library}");
    return;
  }
  for (const auto& e : n.seq) {
    if (!e.is_map()) {
      diags.error(e.loc, "a swap is a map {at: 10s, block: NAME, type: LIB.TYPE, params: {...}}");
      continue;
    }
    check_keys(e, {"at", "block", "type", "params", "library"}, "a swap", diags);
    SwapSpec s;
    s.loc = e.loc;
    const YNode* at = e.find("at");
    const YNode* block = e.find("block");
    if (at == nullptr) diags.error(e.loc, "a swap needs 'at: TIME' (e.g. 10s)");
    else if (auto ns = duration_value(*at, "at", diags)) {
      if (*ns % g.tick_ns != 0 || *ns < 0)
        diags.error(at->loc, "swap time " + format_duration(*ns) +
                                 " is not a non-negative whole multiple of the tick (" + format_duration(g.tick_ns) +
                                 ")");
      s.at_ns = *ns;
    }
    if (block == nullptr || !block->is_scalar()) diags.error(block ? block->loc : e.loc, "a swap needs 'block: NAME'");
    else s.block = block->scalar;
    if (const YNode* t = e.find("type")) {
      if (t->is_scalar()) s.type = t->scalar;
      else diags.error(t->loc, "a swap's 'type' expects LIBRARY.TYPE (e.g. basic.gain), found " + std::string(t->type_name()));
    }
    if (const YNode* p = e.find("params")) {
      if (!p->is_map()) diags.error(p->loc, "swap 'params' expects a map");
      else s.params = *p;
    }
    if (const YNode* l = e.find("library"); l != nullptr && !l->is_scalar()) {
      diags.error(l->loc, "a swap's 'library' expects a file name, found " + std::string(l->type_name()));
    } else if (l != nullptr) {
      fs::path p(l->scalar);
      s.library = p.is_relative() && !g.dir.empty() ? (fs::path(g.dir) / p).string() : p.string();
    }
    g.swaps.push_back(std::move(s));
  }
}

GraphSpec interpret(YNode root, GraphSpec g, const LoadOptions& opts, Diagnostics& diags) {
  for (const auto& s : opts.sets) apply_set(root, s, diags);
  if (!root.is_map()) {
    if (diags.empty()) diags.error(root.loc, "a graph file is a map with tick, blocks, log; found " + std::string(root.type_name()));
    g.root = std::move(root);
    return g;
  }
  std::vector<std::string> keys = {"tick", "duration", "seed", "plugin_paths", "blocks", "log", "include", "on_nan",
                                   "realtime", "swaps", "control_socket", "roles"};
  keys.insert(keys.end(), opts.foreign_keys.begin(), opts.foreign_keys.end());
  check_keys(root, keys, "the graph", diags);
  for (const auto& k : opts.foreign_keys) root.erase(k);
  g.roles_loc = root.loc;
  if (const YNode* r = root.find("roles")) read_roles(*r, g, diags);
  if (const YNode* t = root.find("tick")) {
    g.tick_loc = t->loc;
    if (auto ns = duration_value(*t, "tick", diags)) {
      if (*ns <= 0) diags.error(t->loc, "'tick' must be positive, e.g. 1ms");
      else g.tick_ns = *ns;
    }
  } else {
    g.tick_loc = root.loc;
  }
  if (const YNode* d = root.find("duration")) {
    g.duration_loc = d->loc;
    if (auto ns = duration_value(*d, "duration", diags)) {
      if (*ns < 0) diags.error(d->loc, "'duration' must not be negative");
      else if (*ns % g.tick_ns != 0)
        diags.error(d->loc, "'duration' " + format_duration(*ns) + " is not a whole multiple of the tick (" +
                                format_duration(g.tick_ns) + ")");
      else g.duration_ns = *ns;
    }
  }
  if (const YNode* n = root.find("on_nan")) {
    if (n->is_scalar() && (n->scalar == "fault" || n->scalar == "ignore")) g.nan_is_fault = n->scalar == "fault";
    else diags.error(n->loc, "'on_nan' expects fault or ignore");
  }
  if (const YNode* r = root.find("realtime")) read_realtime(*r, g, diags);
  if (const YNode* sw = root.find("swaps")) read_swaps(*sw, g, diags);
  if (const YNode* cs = root.find("control_socket")) {
    if (cs->is_scalar() && !cs->scalar.empty()) g.control_socket = cs->scalar;
    else diags.error(cs->loc, "'control_socket' expects a path");
  }
  if (const YNode* s = root.find("seed")) {
    std::uint64_t v = 0;
    const auto& t = s->scalar;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (!s->is_scalar() || ec != std::errc() || p != t.data() + t.size())
      diags.error(s->loc, "'seed' expects a non-negative integer");
    else
      g.seed = v;
  }
  if (const YNode* pp = root.find("plugin_paths")) {
    if (!pp->is_seq()) diags.error(pp->loc, "'plugin_paths' expects a list of folders");
    else
      for (const auto& e : pp->seq) {
        if (!e.is_scalar()) {
          diags.error(e.loc, "'plugin_paths' entries are folder names, found " + std::string(e.type_name()));
          continue;
        }
        fs::path p(e.scalar);
        g.plugin_paths.push_back(p.is_relative() && !g.dir.empty() ? (fs::path(g.dir) / p).string() : p.string());
      }
  }
  g.cli_plugin_paths = opts.plugin_paths;
  if (YNode* b = root.find("blocks")) {
    if (!b->is_map()) diags.error(b->loc, "'blocks' expects a map of NAME: {type, params, inputs}");
    else {
      g.blocks.reserve(b->map.size());
      for (auto& [k, v] : b->map) read_block(k, v, g, diags);
    }
  } else {
    diags.error(root.loc, "the graph has no 'blocks' section");
  }
  if (const YNode* l = root.find("log")) read_log(*l, g, diags);
  // the document is not kept: every section is read into the spec (its blocks' params and
  // inputs were moved out of it), and a big graph's skeleton would only hold memory
  return g;
}

}  // namespace

GraphSpec read_graph_file(const std::string& path, const LoadOptions& opts, Diagnostics& diags) {
  GraphSpec g;
  if (path.find('\0') != std::string::npos) {  // the system would open another file, the one before the NUL
    g.file = printable_path(path);
    diags.error(Location{g.file, 0, 0}, "a path with a NUL byte in it: not a graph file");
    return g;
  }
  g.file = path;
  g.dir = fs::path(path).parent_path().string();
  std::vector<std::string> stack;
  YNode root = load_with_includes(path, diags, Location{path, 0, 0}, stack, g.sources);
  if (root.is_null() && !diags.empty()) return g;
  return interpret(std::move(root), std::move(g), opts, diags);
}

GraphSpec read_graph_text(const std::string& text, const std::string& name, const LoadOptions& opts,
                          Diagnostics& diags) {
  GraphSpec g;
  g.file = name;
  YNode root = parse_yaml(text, name, diags);
  if (root.is_map() && root.find("include") != nullptr)
    diags.error(root.find("include")->loc, "'include' is only supported in graph files");
  if (root.is_null() && !diags.empty()) return g;
  return interpret(std::move(root), std::move(g), opts, diags);
}

}  // namespace pneuma
