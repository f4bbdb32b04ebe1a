#include "testfile.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "pneuma/base/units.hpp"

namespace pneuma::graphtest {

namespace fs = std::filesystem;

namespace {

struct KindInfo {
  Kind kind;
  const char* name;
};
constexpr KindInfo kKinds[] = {{Kind::max, "max"},
                               {Kind::min, "min"},
                               {Kind::abs, "abs"},
                               {Kind::rms_error, "rms_error"},
                               {Kind::max_error, "max_error"},
                               {Kind::settle, "settle"},
                               {Kind::no_fault, "no_fault"},
                               {Kind::tripped, "tripped"},
                               {Kind::not_tripped, "not_tripped"},
                               {Kind::swap, "swap"}};
constexpr std::size_t kMaxCases = 10000;  ///< cases one test file may expand to
/// What the expanded cases of a file hold in all, each case its own copy: its expectations,
/// overrides and golden signals and tolerances (a 4 KB file of 10 000 cases of 170
/// expectations took half a gigabyte without a bound; at 200 000 entries a 1.3 KB file
/// still took 62 MB, 220 MB under the sanitizers).
constexpr std::size_t kMaxCaseEntries = 50000;
constexpr const char* kKindList = "max, min, abs, rms_error, max_error, settle, no_fault, tripped, not_tripped, swap";

std::optional<double> number(const YNode& n, const std::string& what, Diagnostics& d) {
  if (n.is_scalar() && !n.quoted && !n.scalar.empty()) {
    char* end = nullptr;
    const double v = std::strtod(n.scalar.c_str(), &end);
    if (end != nullptr && *end == '\0' && std::isfinite(v)) return v;
  }
  d.error(n.loc, "'" + what + "' expects a finite number, found '" + n.scalar + "'");
  return std::nullopt;
}

std::optional<std::int64_t> duration(const YNode& n, const std::string& what, Diagnostics& d) {
  std::string why;
  std::optional<std::int64_t> ns;
  if (n.is_scalar()) ns = parse_duration_ns(n.scalar, why);
  if (!ns) d.error(n.loc, "'" + what + "' expects a duration such as 500ms or 2s" + (why.empty() ? "" : ": " + why));
  return ns;
}

// A duration or number that must not be negative (a window, a hold, a band, a tolerance).
std::optional<std::int64_t> nonnegative_duration(const YNode& n, const std::string& what, Diagnostics& d) {
  auto v = duration(n, what, d);
  if (v && *v < 0) {
    d.error(n.loc, "'" + what + "' must not be negative, found '" + n.scalar + "'");
    return std::nullopt;
  }
  return v;
}
std::optional<double> nonnegative_number(const YNode& n, const std::string& what, Diagnostics& d) {
  auto v = number(n, what, d);
  if (v && *v < 0) {
    d.error(n.loc, "'" + what + "' must not be negative, found '" + n.scalar + "'");
    return std::nullopt;
  }
  return v;
}

// A signal name, or (when `allow_constant`) a number.
SignalArg signal_arg(const YNode& n, const std::string& what, bool allow_constant, Diagnostics& d) {
  SignalArg a;
  a.loc = n.loc;
  if (!n.is_scalar() || n.scalar.empty()) {
    d.error(n.loc, "'" + what + "' expects a signal name (BLOCK.PORT or a role)" +
                       (allow_constant ? std::string(" or a number") : std::string()));
    return a;
  }
  char* end = nullptr;
  const double v = std::strtod(n.scalar.c_str(), &end);
  if (allow_constant && end != n.scalar.c_str() && *end == '\0')
    a.constant = v;
  else
    a.name = n.scalar;
  return a;
}

void check_keys(const YNode& m, const std::vector<std::string>& allowed, const std::string& where, Diagnostics& d) {
  for (const auto& [k, v] : m.map) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || k.scalar == a;
    if (ok) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    d.error(k.loc, "unknown key '" + k.scalar + "' in " + where + "; accepted: " + list);
  }
}

Expectation read_expect(const YNode& e, Diagnostics& d) {
  Expectation x;
  x.loc = e.loc;
  if (!e.is_map() || e.map.empty()) {
    d.error(e.loc, "an 'expect' entry is a map such as {max: BLOCK.PORT, below: 30}");
    return x;
  }
  const auto& [key, val] = e.map.front();  // the kind comes first
  x.loc = key.loc;
  const KindInfo* k = nullptr;
  for (const auto& ki : kKinds)
    if (key.scalar == ki.name) k = &ki;
  if (k == nullptr) {
    d.error(key.loc,
            "unknown expectation kind '" + key.scalar + "'; accepted (as the entry's first key): " + kKindList);
    return x;
  }
  x.kind = k->kind;
  const std::string what = std::string("'") + k->name + "' expectation";
  switch (x.kind) {
    case Kind::max:
    case Kind::min:
    case Kind::abs:
    case Kind::settle:
      x.signal = signal_arg(val, k->name, false, d);
      break;
    case Kind::rms_error:
    case Kind::max_error:
      if (!val.is_seq() || val.seq.size() != 2)
        d.error(val.loc, std::string("'") + k->name + "' expects [SIGNAL, SIGNAL or NUMBER]");
      else {
        x.signal = signal_arg(val.seq[0], k->name, false, d);
        x.ref = signal_arg(val.seq[1], k->name, true, d);
      }
      break;
    case Kind::no_fault:
      if (!val.is_scalar() || val.scalar != "true") d.error(val.loc, "'no_fault' expects 'true'");
      break;
    case Kind::tripped:
    case Kind::not_tripped:
    case Kind::swap:
      x.signal = signal_arg(val, k->name, false, d);
      break;
  }
  std::vector<std::string> keys{k->name, "window"};
  if (x.kind == Kind::max || x.kind == Kind::min || x.kind == Kind::abs || x.kind == Kind::rms_error ||
      x.kind == Kind::max_error)
    keys.insert(keys.end(), {"below", "above", "while"});
  if (x.kind == Kind::settle) keys.insert(keys.end(), {"target", "band", "hold", "within"});
  check_keys(e, keys, what, d);
  if (const YNode* w = e.find("window")) {
    x.window_loc = w->loc;
    if (!w->is_seq() || w->seq.size() != 2)
      d.error(w->loc, "'window' expects [FROM, TO], e.g. [0.5s, 4s]");
    else {
      auto a = nonnegative_duration(w->seq[0], "window", d), b = nonnegative_duration(w->seq[1], "window", d);
      if (a && b) {
        if (*a >= *b) d.error(w->loc, "'window' ends before it starts");
        x.has_window = true;
        x.from_ns = *a;
        x.to_ns = *b;
      }
    }
  }
  if (const YNode* n = e.find("while")) {
    x.while_signal = n->scalar;
    x.while_loc = n->loc;
    if (!n->is_scalar() || n->scalar.empty()) d.error(n->loc, "'while' expects a boolean signal");
  }
  if (const YNode* n = e.find("below"))
    if (auto v = number(*n, "below", d)) x.has_below = true, x.below = *v;
  if (const YNode* n = e.find("above"))
    if (auto v = number(*n, "above", d)) x.has_above = true, x.above = *v;
  const bool bounded = x.kind == Kind::max || x.kind == Kind::min || x.kind == Kind::abs || x.kind == Kind::rms_error ||
                       x.kind == Kind::max_error;
  if (bounded && !x.has_below && !x.has_above)
    d.error(x.loc, what + " needs a bound: 'below: NUMBER' and/or 'above: NUMBER'");
  if (x.kind == Kind::settle) {
    const YNode* t = e.find("target");
    const YNode* b = e.find("band");
    const YNode* h = e.find("hold");
    const YNode* w = e.find("within");
    if (!t || !b || !h || !w) d.error(x.loc, "'settle' needs 'target', 'band', 'hold' and 'within'");
    if (t)
      if (auto v = number(*t, "target", d)) x.target = *v;
    if (b)
      if (auto v = nonnegative_number(*b, "band", d)) x.band = *v;
    if (h)
      if (auto v = nonnegative_duration(*h, "hold", d)) x.hold_ns = *v;
    if (w)
      if (auto v = nonnegative_duration(*w, "within", d)) x.within_ns = *v;
  }
  return x;
}

void read_golden(const YNode& g, const fs::path& dir, Golden& out, Diagnostics& d) {
  out.enabled = true;
  out.loc = g.loc;
  const YNode* f = g.is_map() ? g.find("file") : (g.is_scalar() ? &g : nullptr);
  if (f == nullptr || !f->is_scalar() || f->scalar.empty()) {
    d.error(g.loc, "'golden' expects a file name or {file: F, signals: [...], tolerance: {COLUMN: {abs: A, rel: R}}}");
    return;
  }
  out.file = (dir / f->scalar).lexically_normal().string();
  if (!g.is_map()) return;
  check_keys(g, {"file", "signals", "tolerance"}, "'golden'", d);
  if (const YNode* s = g.find("signals")) {
    if (!s->is_seq())
      d.error(s->loc, "'golden.signals' expects a list of signals");
    else
      for (const auto& n : s->seq) out.signals.emplace_back(n.scalar, n.loc);
  }
  if (const YNode* t = g.find("tolerance")) {
    if (!t->is_map())
      d.error(t->loc, "'golden.tolerance' expects {COLUMN: {abs: A, rel: R}}");
    else
      for (const auto& [k, v] : t->map) {
        ColumnTolerance c{k.scalar, 0.0, 0.0, k.loc};
        if (!v.is_map())
          d.error(v.loc, "tolerance of '" + k.scalar + "' expects {abs: A, rel: R}");
        else {
          check_keys(v, {"abs", "rel"}, "a tolerance", d);
          if (const YNode* a = v.find("abs"))
            if (auto x = nonnegative_number(*a, "abs", d)) c.abs = *x;
          if (const YNode* r = v.find("rel"))
            if (auto x = nonnegative_number(*r, "rel", d)) c.rel = *x;
        }
        out.tolerance.push_back(c);
      }
  }
}

}  // namespace

const char* kind_name(Kind k) {
  for (const auto& ki : kKinds)
    if (ki.kind == k) return ki.name;
  return "?";
}

std::vector<TestCase> read_test_file(const std::string& path, Diagnostics& d) {
  YNode root = load_yaml_file(path, d, Location{path, 0, 0});
  if (!d.empty()) return {};
  if (!root.is_map()) {
    d.error(root.loc.line ? root.loc : Location{path, 1, 1}, "a test file is a map with 'graph:' and 'expect:'");
    return {};
  }
  const fs::path dir = fs::path(path).parent_path();
  TestCase base;
  base.file = path;
  base.name = fs::path(path).stem().string();
  const YNode* g = root.find("graph");
  const YNode* own = root.find("include") ? root.find("include") : root.find("blocks");
  if (own != nullptr) {
    // the test file is the graph: its other keys are the graph's, checked by core's
    // loader, which is told that the test keys are not (LoadOptions::foreign_keys)
    if (g != nullptr)
      d.error(g->loc, "a test file names its graph ('graph: FILE') or is one ('include:', 'blocks:'), not both");
    base.graph = path;
    base.graph_loc = own->loc;
    base.self_graph = true;
  } else if (check_keys(root, {"graph", "set", "duration", "expect", "golden", "matrix"}, "a test file", d);
             g == nullptr || !g->is_scalar() || g->scalar.empty()) {
    d.error(
        g ? g->loc : Location{path, 1, 1},
        "a test file needs 'graph: FILE' (relative to the test file), or is a graph itself ('include:' or 'blocks:')");
  } else {
    base.graph = (dir / g->scalar).lexically_normal().string();
    base.graph_loc = g->loc;
  }
  if (const YNode* s = root.find("set")) {
    if (s->is_seq())
      for (const auto& n : s->seq) base.sets.push_back(n.scalar), base.set_locs.push_back(n.loc);
    else if (s->is_map())
      for (const auto& [k, v] : s->map) {
        if (!v.is_scalar())
          d.error(v.loc,
                  "'set: {" + k.scalar + ": ...}' expects a value; a map or list goes in a list entry, '[KEY={...}]'");
        base.sets.push_back(k.scalar + "=" + v.scalar);
        base.set_locs.push_back(k.loc);
      }
    else
      d.error(s->loc, "'set' expects a list of KEY=VALUE or a map {KEY: VALUE}");
  }
  if (const YNode* n = root.find("duration"))
    if (auto v = duration(*n, "duration", d)) {
      if (*v <= 0) d.error(n->loc, "'duration' must be positive, found '" + n->scalar + "'");
      else base.has_duration = true, base.duration_ns = *v, base.duration_loc = n->loc;
    }
  const YNode* e = root.find("expect");
  if (e == nullptr || !e->is_seq() || e->seq.empty())
    d.error(e ? e->loc : Location{path, 1, 1}, "a test file needs 'expect:', a list of expectations");
  else
    for (const auto& x : e->seq) base.expect.push_back(read_expect(x, d));
  if (const YNode* gd = root.find("golden")) read_golden(*gd, dir, base.golden, d);
  std::vector<TestCase> cases{base};
  if (const YNode* m = root.find("matrix")) {
    // one case per combination: {a: [1, 2], b: [x, y]} gives a=1,b=x a=1,b=y a=2,b=x a=2,b=y
    if (!m->is_map() || m->map.empty())
      d.error(m->loc, "'matrix' expects {KEY: [VALUE, ...], ...}");
    else
      for (const auto& [k, vals] : m->map) {
        if (!vals.is_seq() || vals.seq.empty()) {
          d.error(vals.loc, "matrix key '" + k.scalar + "' expects a list of values");
          continue;
        }
        if (cases.size() * vals.seq.size() > kMaxCases) {  // each case is a run: refuse, do not hang
          d.error(m->loc, "'matrix' expands to more than " + std::to_string(kMaxCases) + " cases; split the test file");
          break;
        }
        // each case is a copy too: refuse what would not fit in memory, before it is made
        const std::size_t per_case = 1 + base.expect.size() + base.sets.size() + m->map.size() +
                                     base.golden.signals.size() + base.golden.tolerance.size();
        if (cases.size() * vals.seq.size() * per_case > kMaxCaseEntries) {
          d.error(m->loc, "'matrix' expands to " + std::to_string(cases.size() * vals.seq.size()) + " cases of " +
                              std::to_string(per_case) + " expectations and overrides each, more than " +
                              std::to_string(kMaxCaseEntries) + " in all; split the test file");
          break;
        }
        std::vector<TestCase> next;
        for (const auto& c : cases)
          for (const auto& v : vals.seq) {
            if (!v.is_scalar()) {
              d.error(v.loc, "matrix values are scalars (a number, a duration, a name)");
              continue;
            }
            TestCase n = c;
            const std::string kv = k.scalar + "=" + v.scalar;
            n.sets.push_back(kv);
            n.set_locs.push_back(v.loc);
            n.name =
                c.name.back() == ']' ? c.name.substr(0, c.name.size() - 1) + "," + kv + "]" : c.name + "[" + kv + "]";
            if (n.golden.enabled) {
              const fs::path gp(n.golden.file);
              std::string tag = n.name.substr(n.name.find('[') + 1);
              tag.pop_back();
              for (char& ch : tag)
                if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-') ch = '_';
              n.golden.file = (gp.parent_path() / (gp.stem().string() + "." + tag + gp.extension().string())).string();
            }
            next.push_back(std::move(n));
          }
        cases = std::move(next);
      }
  }
  if (!d.empty()) return {};
  return cases;
}

}  // namespace pneuma::graphtest
