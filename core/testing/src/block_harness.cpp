// BlockHarness: one block configured by core's Config, its ports bound to arenas of its
// own (outputs first, then one slot range per input), stepped by hand.
#include "pneuma/testing/block_harness.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <type_traits>

#include "pneuma/runtime/framework.hpp"
#include "pneuma/runtime/instance.hpp"
#include "pneuma/base/text.hpp"
#include "pneuma/base/units.hpp"

namespace pneuma {

namespace {

Location at(const CallSite& w) {
  return {w.file_name(), static_cast<int>(w.line()), static_cast<int>(w.column())};
}

bool is_identifier(const std::string& s) {
  return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// The parameters as the YAML map a graph's params: would be, every node at the call.
YNode params_node(const BlockHarness::Params& params, const Location& where, Diagnostics& diags) {
  YNode map;
  map.type = YNode::Type::map;
  map.loc = where;
  for (const auto& [key, text] : params) {
    if (!is_identifier(key)) {
      diags.error(where, "parameter name '" + key + "' is not a name (letters, digits, '_')");
      continue;
    }
    YNode k;
    k.type = YNode::Type::scalar;
    k.scalar = key;
    k.loc = where;
    map.map.emplace_back(std::move(k), parse_yaml(text, where.file, diags, where.line - 1, where.col - 1));
  }
  return map;
}

std::int64_t duration_ns(const std::string& text, const char* what, const Location& where, Diagnostics& diags) {
  std::string why;
  const auto ns = parse_duration_ns(text, why);
  if (!ns || *ns <= 0) {
    diags.error(where, std::string(what) + " '" + text + "' is not a positive duration" + (why.empty() ? "" : ": " + why));
    return 0;
  }
  return *ns;
}

}  // namespace

BlockHarness::BlockHarness(const std::string& type, const Params& params, Options opts, Where where)
    : loader_(std::make_unique<PluginLoader>(opts.plugin_paths)) {
  const Location loc = at(where);
  Diagnostics diags;
  inst_.name = opts.name;
  inst_.type = type;
  inst_.loc = inst_.type_loc = loc;
  tick_ns_ = duration_ns(opts.tick, "tick", loc, diags);
  if (!opts.period.empty() && tick_ns_ > 0) {
    const std::int64_t p = duration_ns(opts.period, "period", loc, diags);
    if (p > 0 && p % tick_ns_ != 0)
      diags.error(loc, "block '" + inst_.name + "': period " + format_duration(p) +
                           " is not a positive whole multiple of the tick (" + format_duration(tick_ns_) + ")");
    else if (p > 0)
      inst_.period_ticks = p / tick_ns_;
  }
  inst_.param_values = params_node(params, loc, diags);
  const BlockType* bt = nullptr;
  const auto dot = type.find('.');
  if (dot == std::string::npos || dot == 0) {
    diags.error(loc, "block '" + inst_.name + "': type '" + type + "' is not LIB.TYPE");
  } else if (diags.empty()) {
    const std::string lib = type.substr(0, dot);
    std::string cause;
    try {
      inst_.library = &loader_->get(lib);
      bt = inst_.library->find(type.substr(dot + 1));
    } catch (const std::exception& e) {
      cause = e.what();
    }
    if (bt == nullptr)
      diags.error(loc, "block '" + inst_.name + "': unknown block type '" + type + "'" +
                           (cause.empty() ? "" : " (" + cause + ")") + "; known types: " + detail::known_types(*loader_));
  }
  if (bt != nullptr) detail::configure_instance(inst_, *bt, inst_.param_values, diags, opts.seed, tick_ns_, &fault_);
  if (!diags.empty()) throw GraphError(std::move(diags));

  std::size_t n[3] = {0, 0, 0};
  for (auto& o : inst_.outputs) {
    o.slot = n[static_cast<int>(o.type.kind)];
    n[static_cast<int>(o.type.kind)] += o.type.size;
  }
  for (int k = 0; k < 3; ++k) first_input_[k] = n[k];
  for (auto& in : inst_.inputs) {
    in.slot = n[static_cast<int>(in.type.kind)];
    n[static_cast<int>(in.type.kind)] += in.type.size;
  }
  reals_.assign(n[0] + 1, 0.0);
  ints_.assign(n[1] + 1, 0);
  bools_ = std::make_unique<bool[]>(n[2] + 1);
  for (auto& o : inst_.outputs) {
    void* slot = o.type.kind == Kind::real      ? static_cast<void*>(&reals_[o.slot])
                 : o.type.kind == Kind::integer ? static_cast<void*>(&ints_[o.slot])
                                                : static_cast<void*>(&bools_[o.slot]);
    detail::Framework::attach_output(o.port, o.type.kind, slot, o.type.size);
  }
  for (auto& in : inst_.inputs) {
    in.source = "(fixed by the harness)";
    const void* slot = in.type.kind == Kind::real      ? static_cast<const void*>(input_slot<double>(in))
                       : in.type.kind == Kind::integer ? static_cast<const void*>(input_slot<std::int64_t>(in))
                                                       : static_cast<const void*>(input_slot<bool>(in));
    detail::Framework::attach_input(in.port, in.type.kind, slot, in.type.size);
    in.bound = in.type.kind == Kind::real      ? static_cast<const void*>(input_slot<double>(in))
               : in.type.kind == Kind::integer ? static_cast<const void*>(input_slot<std::int64_t>(in))
                                               : static_cast<const void*>(input_slot<bool>(in));
  }
  fixed_.assign(inst_.inputs.size(), false);
}

BlockHarness::~BlockHarness() {
  if (active_ && inst_.block) inst_.block->deactivate();
}

template <class T>
T* BlockHarness::input_slot(const PortInfo& in) {
  if constexpr (std::is_same_v<T, double>) return &reals_[in.slot];
  else if constexpr (std::is_same_v<T, std::int64_t>) return &ints_[in.slot];
  else return &bools_[in.slot];
}

void BlockHarness::fail(const Where& where, std::string message) const {
  Diagnostics d;
  d.error(at(where), std::move(message));
  throw GraphError(std::move(d));
}

const PortInfo& BlockHarness::input_port(std::string_view name, const Where& where) const {
  for (const auto& in : inst_.inputs)
    if (in.name == name) return in;
  fail(where, detail::no_input_error(inst_, std::string(name)));
}

const PortInfo& BlockHarness::output_port(std::string_view name, const Where& where) const {
  for (const auto& o : inst_.outputs)
    if (o.name == name) return o;
  fail(where, detail::no_output_error(inst_, std::string(name)));
}

void BlockHarness::mark_fixed(const PortInfo& in) {
  fixed_[static_cast<std::size_t>(&in - inst_.inputs.data())] = true;
}

namespace {
std::string who(const BlockInstance& inst, const PortInfo& in) {
  return "block '" + inst.name + "': input '" + in.name + "'";
}
}  // namespace

BlockHarness& BlockHarness::fix(std::string_view input, double v, Where where) {
  return fix(input, std::span<const double>(&v, 1), where);
}

BlockHarness& BlockHarness::fix(std::string_view input, int v, Where where) {
  const PortInfo& in = input_port(input, where);
  if (in.type.kind == Kind::integer) return fix(input, static_cast<std::int64_t>(v), where);
  return fix(input, static_cast<double>(v), where);
}

template <class T>
BlockHarness& BlockHarness::fix_scalar(std::string_view input, T v, const Where& where) {
  const PortInfo& in = input_port(input, where);
  constexpr Kind kind = pneuma::detail::KindOf<T>::value;
  if (in.type.kind != kind)
    fail(where, "type mismatch: " + who(inst_, in) + " is " + to_string(in.type) + " but the value is " +
                    to_string(PortType{kind, 1}));
  if (in.type.size != 1) fail(where, detail::constant_size_error(who(inst_, in), in.type, 1));
  *input_slot<T>(in) = v;
  mark_fixed(in);
  return *this;
}

BlockHarness& BlockHarness::fix(std::string_view input, std::int64_t v, Where where) {
  return fix_scalar(input, v, where);
}

BlockHarness& BlockHarness::fix(std::string_view input, bool v, Where where) { return fix_scalar(input, v, where); }

BlockHarness& BlockHarness::fix(std::string_view input, std::initializer_list<double> v, Where where) {
  return fix(input, std::span<const double>(v.begin(), v.size()), where);
}

BlockHarness& BlockHarness::fix(std::string_view input, std::span<const double> v, Where where) {
  const PortInfo& in = input_port(input, where);
  if (in.type.kind != Kind::real)
    fail(where, "type mismatch: " + who(inst_, in) + " is " + to_string(in.type) + " but the value is " +
                    to_string(PortType{Kind::real, static_cast<std::uint32_t>(v.size())}));
  if (v.size() != in.type.size) fail(where, detail::constant_size_error(who(inst_, in), in.type, v.size()));
  std::copy(v.begin(), v.end(), input_slot<double>(in));
  mark_fixed(in);
  return *this;
}

BlockHarness& BlockHarness::fix(std::string_view input, const char* text, Where where) {
  const PortInfo& in = input_port(input, where);
  const Location loc = at(where);
  Diagnostics d;
  const YNode v = parse_yaml(text, loc.file, d, loc.line - 1, loc.col - 1);
  if (d.empty()) {
    // read into a copy first: a refused constant leaves the value fixed before as it was
    std::vector<std::int64_t> copy(in.type.size);  // 8 bytes an element holds a double, an int64 or a bool
    if (detail::read_constant(in, v, who(inst_, in), d, copy.data())) {
      void* dest = in.type.kind == Kind::real      ? static_cast<void*>(input_slot<double>(in))
                   : in.type.kind == Kind::integer ? static_cast<void*>(input_slot<std::int64_t>(in))
                                                   : static_cast<void*>(input_slot<bool>(in));
      const std::size_t width = in.type.kind == Kind::boolean ? sizeof(bool) : sizeof(std::int64_t);
      std::memcpy(dest, copy.data(), in.type.size * width);
      mark_fixed(in);
    }
  }
  if (!d.empty()) throw GraphError(std::move(d));
  return *this;
}

void BlockHarness::step(Where where) {
  if (!active_) {
    Diagnostics d;
    for (std::size_t i = 0; i < inst_.inputs.size(); ++i)
      if (!fixed_[i])
        d.error(at(where), detail::not_connected_error(inst_, inst_.inputs[i]) + " (a harness: fix(\"" +
                               inst_.inputs[i].name + "\", …))");
    if (!d.empty()) throw GraphError(std::move(d));
    inst_.block->activate();
    active_ = true;
  }
  inst_.block->step(now());
}

void BlockHarness::update(Where where) {
  if (!active_) fail(where, "block '" + inst_.name + "': update() before the first step()");
  if (inst_.uses_update) inst_.block->update(now());
  n_ += inst_.period_ticks;
}

void BlockHarness::tick(int n, Where where) {
  for (int k = 0; k < n; ++k) {
    step(where);
    update(where);
  }
}

Tick BlockHarness::now() const { return {n_, static_cast<double>(n_ * tick_ns_) / 1e9}; }

double BlockHarness::output(std::string_view name, Where where) const {
  const PortInfo& o = output_port(name, where);
  if (o.type.size != 1)
    fail(where, "block '" + inst_.name + "': output '" + o.name + "' is " + to_string(o.type) +
                    "; read an element with output(\"" + o.name + "\", i)");
  return output(name, 0, where);
}

double BlockHarness::output(std::string_view name, std::size_t i, Where where) const {
  const PortInfo& o = output_port(name, where);
  if (i >= o.type.size)
    fail(where, "block '" + inst_.name + "': index " + std::to_string(i) + " is out of range for output '" + o.name +
                    "' (" + to_string(o.type) + ")");
  switch (o.type.kind) {
    case Kind::real: return reals_[o.slot + i];
    case Kind::integer: return static_cast<double>(ints_[o.slot + i]);
    case Kind::boolean: return bools_[o.slot + i] ? 1.0 : 0.0;
  }
  return 0.0;
}

std::vector<double> BlockHarness::outputs(std::string_view name, Where where) const {
  const PortInfo& o = output_port(name, where);
  std::vector<double> v(o.type.size);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = output(name, i, where);
  return v;
}

void BlockHarness::enter_safe_state(const char* reason) { inst_.block->on_fault(reason); }

std::vector<double> BlockHarness::state(std::string_view name, Where where) const {
  for (const auto& s : inst_.block->state_entries())
    if (s.name == name) {
      std::vector<double> v(s.size);
      for (std::size_t i = 0; i < s.size; ++i)
        v[i] = s.kind == Kind::real      ? static_cast<const double*>(s.data)[i]
               : s.kind == Kind::integer ? static_cast<double>(static_cast<const std::int64_t*>(s.data)[i])
                                         : (static_cast<const bool*>(s.data)[i] ? 1.0 : 0.0);
      return v;
    }
  std::vector<std::string> names;
  for (const auto& s : inst_.block->state_entries()) names.push_back(s.name);
  fail(where, "block '" + inst_.name + "' (" + inst_.type + ") has no state '" + std::string(name) +
                  "'; state: " + (names.empty() ? "none" : join(names, ", ")));
}

}  // namespace pneuma
