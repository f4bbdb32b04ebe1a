#include "pneuma/runtime/swap.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "pneuma/runtime/framework.hpp"
#include "pneuma/base/files.hpp"
#include "pneuma/base/units.hpp"

#include "pneuma/runtime/instance.hpp"
#include "schedule.hpp"

namespace pneuma {

namespace fs = std::filesystem;

namespace {

std::atomic<int> g_copy_counter{0};

std::string describe(const BlockInstance& b) {
  return b.type + (b.library ? " (" + b.library->name() + " " + b.library->version() + ")" : "");
}

constexpr std::uint64_t kMaxLibraryBytes = 1ull << 30;

// A rebuilt library is loaded from a copy under a name of its own: the dynamic loader
// identifies libraries by path and inode, and a loaded file must never be overwritten.
// The copy goes into a private folder (mkdtemp: a fresh name, mode 0700, so no other
// user can have planted a file or a link in it), is created with O_CREAT | O_EXCL |
// O_NOFOLLOW (anything already there is refused, never followed) and is removed, with
// its folder, as soon as it is mapped.
std::unique_ptr<PluginLibrary> load_copy(const std::string& path) {
  const int src = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (src < 0) throw std::runtime_error("cannot read library file '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(src, &st) != 0 || !S_ISREG(st.st_mode) || static_cast<std::uint64_t>(st.st_size) > kMaxLibraryBytes) {
    ::close(src);
    throw std::runtime_error("library file '" + path + "' is " +
                             (S_ISREG(st.st_mode) ? std::string("larger than 1 GiB") : std::string(file_kind(st.st_mode))) +
                             ", not a shared library");
  }
  const char* tmp = std::getenv("TMPDIR");
  std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/pneuma-swap-XXXXXX";
  if (::mkdtemp(dir.data()) == nullptr) {
    const int e = errno;
    ::close(src);
    throw std::runtime_error("cannot make a private folder for the copy of '" + path + "': " + std::strerror(e));
  }
  std::string name = fs::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") name = "library.so";
  const std::string copy = dir + "/" + name;
  auto cleanup = [&] {
    ::unlink(copy.c_str());
    ::rmdir(dir.c_str());
  };
  std::unique_ptr<PluginLibrary> lib;
  try {
    const int dst = ::open(copy.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (dst < 0) throw std::runtime_error("cannot create '" + copy + "': " + std::strerror(errno));
    try {
      char buf[1 << 16];
      for (;;) {
        const ssize_t n = ::read(src, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw std::runtime_error("cannot read library file '" + path + "': " + std::strerror(errno));
        if (n == 0) break;
        write_all(dst, {buf, static_cast<std::size_t>(n)}, copy, "the copy of the library");
      }
    } catch (...) {
      ::close(dst);
      throw;
    }
    if (::close(dst) != 0) throw std::runtime_error("cannot write '" + copy + "': " + std::strerror(errno));
    lib = PluginLibrary::load(copy);
  } catch (...) {
    ::close(src);
    cleanup();
    throw;
  }
  ::close(src);
  cleanup();  // the mapping stays; nothing is left behind
  return lib;
}

}  // namespace

// Only blocks that drive actuators can hold the graph in a safety trip.
const BlockInstance* Graph::tripped_block() const noexcept {
  for (const auto& b : blocks_)
    if (b.drives_actuators && b.block && b.block->tripped()) return &b;
  return nullptr;
}

std::unique_ptr<SwapPlan> Graph::prepare_swap(const std::string& block, const std::string& type_in,
                                              const YNode& params, const std::string& library, const Location& where,
                                              Diagnostics& diags) {
  auto it = std::find_if(blocks_.begin(), blocks_.end(), [&](const BlockInstance& b) { return b.name == block; });
  if (it == blocks_.end()) {
    std::string names;
    for (const auto& b : blocks_) names += (names.empty() ? "" : ", ") + b.name;
    diags.error(where, "swap: no block named '" + block + "'; blocks: " + names);
    return nullptr;
  }
  auto plan = std::make_unique<SwapPlan>();
  plan->loc = where;
  plan->block_index = static_cast<std::size_t>(it - blocks_.begin());
  // a scheduled swap that follows another on the same block is checked against that one
  const BlockInstance* current = &*it;
  for (const auto& s : scheduled_)
    if (s->block_index == plan->block_index) current = &s->incoming;
  const std::string type = type_in.empty() ? current->type : type_in;
  const std::string who = "swap of '" + block + "' to " + type;
  const auto dot = type.find('.');
  if (dot == std::string::npos) {
    diags.error(where, who + ": type must be LIBRARY.TYPE");
    return nullptr;
  }
  const std::string lib_name = type.substr(0, dot), tname = type.substr(dot + 1);
  PluginLibrary* lib = nullptr;
  try {
    if (!library.empty()) {
      plan->library = load_copy(library);
      if (plan->library->name() != lib_name) {
        diags.error(where, who + ": '" + library + "' is library '" + plan->library->name() + "', not '" + lib_name + "'");
        return nullptr;
      }
      lib = plan->library.get();
    } else if (auto l = libs_.find(lib_name); l != libs_.end()) {
      lib = l->second.get();
    } else {
      PluginLoader loader(spec_.cli_plugin_paths, spec_.plugin_paths);
      PluginLibrary& got = loader.get(lib_name);
      lib = &got;
      plan->library = std::move(loader.loaded().begin()->second);
    }
  } catch (const std::exception& e) {
    diags.error(where, who + ": " + e.what());
    return nullptr;
  }
  const BlockType* bt = lib->find(tname);
  if (bt == nullptr) {
    std::string known;
    for (const auto& t : lib->types()) known += (known.empty() ? "" : ", ") + lib_name + "." + t.name;
    diags.error(where, who + ": library '" + lib_name + "' has no type '" + tname + "'; types: " + known);
    return nullptr;
  }
  BlockInstance& in = plan->incoming;
  in.name = current->name;
  in.type = type;
  in.loc = current->loc;
  in.type_loc = where;
  in.library = lib;
  in.period_ticks = current->period_ticks;
  in.offset_ticks = current->offset_ticks;
  in.order = current->order;
  in.param_values = current->type == type ? current->param_values : YNode{};
  if (params.is_map()) {
    if (!in.param_values.is_map()) in.param_values = params;
    else merge_into(in.param_values, params);
  }
  const std::size_t before = diags.size();
  if (!detail::configure_instance(in, *bt, in.param_values, diags, spec_.seed, spec_.tick_ns, &fault_)) {
    if (diags.size() == before) diags.error(where, who + ": configure failed");
    return nullptr;
  }
  // ports: every input of the new block must exist in the old one with the same type,
  // every output of the old one must exist in the new one with the same type
  // the spare outputs this plan takes go back when it is refused (and when it is retired
  // without a commit: retire)
  const std::size_t spare_before[3] = {spare_next_[0], spare_next_[1], spare_next_[2]};
  auto refuse = [&](const std::string& why) {
    for (int k = 0; k < 3; ++k) spare_next_[k] = spare_before[k];
    diags.error(where, who + " refused: " + why);
    return nullptr;
  };
  for (auto& p : in.inputs) {
    auto o = std::find_if(current->inputs.begin(), current->inputs.end(), [&](const PortInfo& q) { return q.name == p.name; });
    if (o == current->inputs.end()) return refuse("input '" + p.name + "' (" + to_string(p.type) + ") is not connected in the graph");
    if (!(o->type == p.type))
      return refuse("input '" + p.name + "' is " + to_string(p.type) + " in the new block, " + to_string(o->type) + " in the graph");
    const PortInfo* src =
        o->src_block >= 0
            ? &blocks_[static_cast<std::size_t>(o->src_block)].outputs[static_cast<std::size_t>(o->src_port)]
            : nullptr;
    // a constant was converted to the old input's unit
    const std::string why = src ? unit_conflict(src->unit, src->type.size, o->src_elem, p.unit, p.type.size)
                                : unit_conflict(o->unit, o->type.size, -1, p.unit, p.type.size);
    if (!why.empty())
      return refuse("input '" + p.name + "' [" + p.unit + "] would read '" + o->source + "' [" +
                    (src ? src->unit : o->unit) + "]: " + why);
    p.source = o->source;
    p.loc = o->loc;
    p.src_block = o->src_block;
    p.src_port = o->src_port;
    p.src_elem = o->src_elem;
    p.bound = o->bound;
    detail::Framework::attach_input(p.port, p.type.kind, p.bound, p.type.size);
  }
  for (const auto& o : current->outputs) {
    auto n = std::find_if(in.outputs.begin(), in.outputs.end(), [&](const PortInfo& q) { return q.name == o.name; });
    if (n == in.outputs.end()) return refuse("output '" + o.name + "' (" + to_string(o.type) + ") of '" + block + "' is missing");
    if (!(n->type == o.type))
      return refuse("output '" + o.name + "' is " + to_string(n->type) + " in the new block, " + to_string(o.type) + " in the graph");
    const auto port = static_cast<int>(&o - current->outputs.data());
    for (const auto& b : blocks_)
      for (const auto& i : b.inputs)
        if (i.src_block == static_cast<int>(plan->block_index) && i.src_port == port)
          if (const std::string why = unit_conflict(n->unit, n->type.size, i.src_elem, i.unit, i.type.size);
              !why.empty())
            return refuse("output '" + o.name + "' [" + n->unit + "] feeds '" + b.name + "." + i.name + "' [" + i.unit +
                          "]: " + why);
  }
  for (auto& p : in.outputs) {
    auto o = std::find_if(current->outputs.begin(), current->outputs.end(), [&](const PortInfo& q) { return q.name == p.name; });
    const auto k = static_cast<int>(p.type.kind);
    if (o != current->outputs.end()) {
      p.slot = o->slot;
    } else {
      if (spare_next_[k] + p.type.size > spare_end_[k])
        return refuse("no room for its extra output '" + p.name + "' (the graph keeps " +
                      std::to_string(k == 0 ? kSpareReals : kSpareOther) + " spare elements)");
      p.slot = spare_next_[k];
      spare_next_[k] += p.type.size;
    }
    detail::Framework::attach_output(p.port, p.type.kind, slot_address(p.type.kind, p.slot), p.type.size);
  }
  // the schedule stays: what the new block reads in step() must already run before it
  for (std::size_t i = 0; i < in.inputs.size(); ++i) {
    const auto& p = in.inputs[i];
    if (p.src_block < 0 || !detail::read_in_step(in, i)) continue;
    const auto& src = blocks_[static_cast<std::size_t>(p.src_block)];
    if (src.order >= in.order)
      return refuse("it reads input '" + p.name + "' within the tick, but its source '" + src.name +
                    "' runs after it (a feedback path through a delaying block); the schedule would change");
  }
  if (in.uses_update != current->uses_update) {
    // update() is called from the precomputed list; a change would need a new list
    return refuse(std::string("the new block ") + (in.uses_update ? "uses" : "does not use") +
                  " update(), the old one " + (current->uses_update ? "does" : "does not"));
  }
  in.drives_actuators = current->drives_actuators || in.drives_actuators;
  for (auto& dst : detail::Framework::states(*in.block))
    for (const auto& src : current->block->state_entries())
      if (src.name == dst.name && src.kind == dst.kind && src.size == dst.size) {
        plan->copies.emplace_back(std::span(static_cast<std::byte*>(dst.data), dst.bytes()),
                                  std::span(static_cast<const std::byte*>(src.data), src.bytes()));
        break;
      }
  for (int k = 0; k < 3; ++k) {
    plan->spare_from[k] = spare_before[k];
    plan->spare_to[k] = spare_next_[k];
  }
  plan->from = describe(*current);
  plan->to = describe(in);
  in.block->activate();
  return plan;
}

namespace {
/// Exchanges what differs between the running instance and the incoming one: the
/// instance, its type, library, ports, parameters. Name, place, rate and position in the
/// schedule are equal by construction (prepare_swap copies them). Member by member:
/// pointers and small-string buffers only, no allocation, and a third of the work of a
/// std::swap of the whole record (three moves of every member).
[[gnu::noinline]] void exchange(BlockInstance& a, BlockInstance& b) noexcept {
  using std::swap;
  swap(a.block, b.block);
  swap(a.object_size, b.object_size);
  swap(a.library, b.library);
  a.type.swap(b.type);
  swap(a.type_loc, b.type_loc);
  a.inputs.swap(b.inputs);
  a.outputs.swap(b.outputs);
  a.params.swap(b.params);
  a.relations.swap(b.relations);
  swap(a.uses_update, b.uses_update);
  swap(a.drives_actuators, b.drives_actuators);
  YNode &p = a.param_values, &q = b.param_values;  // member by member: std::swap would move three times
  swap(p.type, q.type);
  p.scalar.swap(q.scalar);
  swap(p.quoted, q.quoted);
  p.seq.swap(q.seq);
  p.map.swap(q.map);
  swap(p.loc, q.loc);
}
}  // namespace

bool Graph::commit_swap(SwapPlan& plan) noexcept {
  if (tripped_block() != nullptr) {
    plan.refused.store(true, std::memory_order_release);
    return false;
  }
  BlockInstance& cur = blocks_[plan.block_index];
  Block& from = *cur.block;
  Block& to = *plan.incoming.block;
  for (const auto& [dst, src] : plan.copies) std::memcpy(dst.data(), src.data(), dst.size());
  try {
    to.handover(from);
  } catch (...) {
    plan.refused.store(true, std::memory_order_release);
    return false;
  }
  exec_[static_cast<std::size_t>(cur.order)].block = &to;
  exchange(cur, plan.incoming);  // no allocation
  plan.committed_tick.store(n_, std::memory_order_release);
  return true;
}

void Graph::apply_scheduled() noexcept {
  while (next_scheduled_ < scheduled_.size() && scheduled_[next_scheduled_]->at_tick == n_) {
    SwapPlan& p = *scheduled_[next_scheduled_];
    commit_swap(p);
    if (applied_.size() < applied_.capacity()) applied_.emplace_back(n_, &p);
    ++next_scheduled_;
  }
  next_scheduled_tick_ = next_scheduled_ < scheduled_.size() ? scheduled_[next_scheduled_]->at_tick : -1;
}

void Graph::retire(std::unique_ptr<SwapPlan> plan) {
  if (!plan) return;
  if (plan->committed_tick.load() >= 0) {
    if (plan->incoming.block) plan->incoming.block->deactivate();
    plan->incoming.block.reset();  // the old instance
  } else {
    plan->incoming.block.reset();  // never ran
    // its spare outputs are free again, unless a later plan took spare ones after them
    for (int k = 0; k < 3; ++k)
      if (spare_next_[k] == plan->spare_to[k]) spare_next_[k] = plan->spare_from[k];
  }
  if (plan->library) {
    const bool used = std::any_of(blocks_.begin(), blocks_.end(),
                                  [&](const BlockInstance& b) { return b.library == plan->library.get(); });
    if (used) libs_.emplace(plan->library->path() + "#" + std::to_string(g_copy_counter++), std::move(plan->library));
  }
  plan.reset();
  for (auto it = libs_.begin(); it != libs_.end();) {
    PluginLibrary* l = it->second.get();
    bool used = std::any_of(blocks_.begin(), blocks_.end(), [&](const BlockInstance& b) { return b.library == l; });
    for (const auto& s : scheduled_) used = used || s->incoming.library == l;
    it = used ? std::next(it) : libs_.erase(it);
  }
}

namespace {
/// One read per cache line of [p, p + n).
double touch(const void* p, std::size_t n) noexcept {
  const auto* c = static_cast<const unsigned char*>(p);
  double sink = 0;
  for (std::size_t i = 0; i < n; i += 64) sink += c[i];
  if (n > 0) sink += c[n - 1];
  return sink;
}
/// Each cache line of [p, p + n) written with the value it holds: the line comes to this
/// core's cache for writing (a line only read would still be shared with the core that
/// prepared it, and the first write at the boundary would wait for that core to drop it).
/// For memory no other thread touches while this runs.
void own(void* p, std::size_t n) noexcept {
  auto* c = static_cast<volatile unsigned char*>(p);
  for (std::size_t i = 0; i < n; i += 64) c[i] = c[i];
  if (n > 0) c[n - 1] = c[n - 1];
}
}  // namespace

void warm_swap(SwapPlan& plan) noexcept {
  // the record commit exchanges with the running one (not the atomics: the preparing
  // thread may be reading them)
  own(&plan.incoming, sizeof plan.incoming);
  double sink = touch(&plan, sizeof plan);
  for (const auto& [dst, src] : plan.copies) {
    for (const std::byte b : src) sink += static_cast<double>(b);
    for (const std::byte b : dst) sink += static_cast<double>(b);
  }
  BlockInstance& in = plan.incoming;
  if (in.block) {
    // the whole new object (ports, model, state: what its first step reads), configured
    // on another thread and so in another core's cache
    own(in.block.get(), in.object_size);
    for (const auto& e : std::as_const(*in.block).state_entries())
      for (const std::byte b : std::span(static_cast<const std::byte*>(e.data), e.bytes())) sink += static_cast<double>(b);
  }
  for (const auto& p : in.inputs) sink += static_cast<double>(p.name.size()) + (p.bound != nullptr ? 1.0 : 0.0);
  for (const auto& p : in.outputs) sink += static_cast<double>(p.name.size() + p.slot);
  sink += static_cast<double>(in.type.size() + in.params.size() + in.relations.size());
  {  // the exchange's code, run on two empty records: in this core's caches at the boundary
    BlockInstance x, y;
    exchange(x, y);
    exchange(x, y);
  }
  // keeps the reads: the compiler may not drop a value that leaves through an asm operand
  asm volatile("" : : "x"(sink));
}

}  // namespace pneuma
