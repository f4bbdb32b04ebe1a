// pneuma.load() → Graph; Graph.run() → Result with numpy arrays; pneuma.blocks().
// A Graph keeps its read spec (the file and its overrides) and the instance built from it
// at load; a run takes that instance, a later run builds a fresh one from the spec, so
// that every run starts from the same state as `pneuma run` does.
#include <pybind11/stl.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "convert.hpp"
#include "interruptible.hpp"
#include "pneuma/services/describe.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/base/units.hpp"
#include "pneuma/analysis/simulate.hpp"
#include "pneuma/record/run_log.hpp"

namespace pneuma::py_bind {

namespace {

// The module's own plugin folders (set by __init__.py from where the module lies),
// searched after the caller's plugin_paths.
std::vector<std::string>& default_plugin_dirs() {
  static std::vector<std::string> dirs;
  return dirs;
}

std::optional<std::int64_t> duration_of(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  std::string why;
  const auto ns = parse_duration_ns(*text, why);
  if (!ns) throw py::value_error("duration '" + *text + "': " + why);
  return ns;
}

struct Result {
  std::vector<std::string> names;
  py::dict arrays;  // name → array
  py::array t, t_ns;
  std::int64_t ticks = 0;
  bool faulted = false;
  std::string reason;
  double wall_s = 0.0;
};

class PyGraph {
 public:
  PyGraph(const std::string& path, const std::vector<std::string>& sets, const std::vector<std::string>& plugin_paths) {
    LoadOptions lo;
    lo.sets = sets;
    lo.plugin_paths = with_defaults(plugin_paths);
    // as Graph::from_file and `pneuma check`: the read's errors, the build's and the log
    // section's, all at once
    Diagnostics d;
    spec_ = read_graph_file(path, lo, d);
    fresh_ = Graph::build(spec_, d);
    if (fresh_) log_columns(*fresh_, d);
    if (!d.empty()) throw GraphError(std::move(d));
  }

  /// The instance built at load, once (called with the GIL held: two Python threads may
  /// run the same Graph at once, each on its own instance).
  std::unique_ptr<Graph> take_fresh() { return std::move(fresh_); }

  /// The C++ part of run(), called with the GIL released; `g` null: a fresh instance.
  analysis::ArrayRun run_native(std::unique_ptr<Graph> g, const std::optional<std::int64_t>& duration_ns,
                             const std::optional<std::vector<std::string>>& signals,
                             const std::atomic<int>* stop = nullptr) const {
    if (!g) g = build();
    const std::int64_t ticks = analysis::run_ticks(*g, duration_ns);
    auto cols = analysis::resolve_signals(*g, signals.value_or(std::vector<std::string>{}));
    const auto& ls = g->spec().log;
    const std::int64_t period = ls.period_ns ? ls.period_ns / g->tick_ns() : 1;
    return analysis::run_into_arrays(*g, std::move(cols), ticks, period, stop);
  }

  Result run(const std::optional<std::string>& duration, const std::optional<std::vector<std::string>>& signals) {
    const auto dur = duration_of(duration);
    auto g = take_fresh();
    analysis::ArrayRun run = run_interruptible(
        [&](const std::atomic<int>* stop) { return run_native(std::move(g), dur, signals, stop); });
    Result r;
    r.ticks = run.result.ticks;
    r.faulted = run.result.faulted || run.result.interrupted;
    r.reason = run.result.reason;
    r.wall_s = run.result.wall_s;
    MemorySink& s = *run.sink;
    r.t = owning_array(s.seconds());
    r.t_ns = owning_array(std::move(s.t_ns));
    for (auto& c : s.cols) {
      r.names.push_back(c.name);
      if (c.kind == Kind::real) r.arrays[py::str(c.name)] = owning_array(std::move(c.real));
      else if (c.kind == Kind::integer) r.arrays[py::str(c.name)] = owning_array(std::move(c.other));
      else r.arrays[py::str(c.name)] = owning_array(std::move(c.other)).attr("astype")("bool");
    }
    return r;
  }

  const GraphSpec& spec() const { return spec_; }

 private:
  std::unique_ptr<Graph> build() const {
    Diagnostics d;
    auto g = Graph::build(spec_, d);
    if (!g) throw GraphError(std::move(d));
    return g;
  }
  GraphSpec spec_;
  std::unique_ptr<Graph> fresh_;
};

// A log file read back (CSV or MCAP) as the Result of the run that wrote it.
Result read_log(const std::string& path) {
  record::RunLog log;
  {
    py::gil_scoped_release nogil;
    log = record::read_run_log(path);
  }
  Result r;
  std::vector<double> seconds(log.t_ns.size());
  for (std::size_t i = 0; i < seconds.size(); ++i) seconds[i] = static_cast<double>(log.t_ns[i]) / 1e9;
  r.t = owning_array(std::move(seconds));
  r.t_ns = owning_array(std::move(log.t_ns));
  for (auto& c : log.columns) {  // the raw words become the arrays without a copy
    r.names.push_back(c.name);
    py::array raw = owning_array(std::move(c.raw));
    if (c.kind == Kind::real) r.arrays[py::str(c.name)] = raw.attr("view")("float64");
    else if (c.kind == Kind::integer) r.arrays[py::str(c.name)] = raw.attr("view")("int64");
    else r.arrays[py::str(c.name)] = raw.attr("astype")("bool");
  }
  if (auto it = log.metadata.find("pneuma.result"); it != log.metadata.end()) {
    const auto& m = it->second;
    if (auto s = m.find("stopped"); s != m.end()) r.faulted = s->second != "end";
    if (auto s = m.find("reason"); s != m.end()) r.reason = s->second;
    if (auto s = m.find("ticks"); s != m.end()) r.ticks = std::atoll(s->second.c_str());
  }
  return r;
}

std::string blocks_json(const std::vector<std::string>& plugin_paths) {
  PluginLoader loader(with_defaults(plugin_paths), {});
  std::vector<std::string> errors;
  Json all = Json::array();
  for (PluginLibrary* lib : loader.load_all(&errors))
    for (const auto& t : lib->types()) all.push_back(describe_json(describe_type(*lib, t)));
  return json_text(all, -1);
}

}  // namespace

std::vector<std::string> with_defaults(std::vector<std::string> paths) {
  const auto& d = default_plugin_dirs();
  paths.insert(paths.end(), d.begin(), d.end());
  return paths;
}

void bind_graph(py::module_& m) {
  m.def("_set_default_plugin_dirs", [](std::vector<std::string> d) { default_plugin_dirs() = std::move(d); });
  m.def("_default_plugin_dirs", [] { return default_plugin_dirs(); });
  m.def("_blocks_json", &blocks_json, py::arg("plugin_paths"));
  m.def("read_log", &read_log, py::arg("path"),
        "A log file (CSV, or MCAP from pneuma run --log FILE.mcap) as a Result: .t [s], .t_ns, result['blk.port'] "
        "(numpy arrays: float64, int64 or bool as the run logged them)");
  py::class_<Result>(m, "Result", "A run's log: .t [s], .t_ns, result['blk.port'] (numpy arrays that own the recorded buffers)")
      .def_readonly("names", &Result::names, "the logged columns, as in the CSV header after t")
      .def_readonly("signals", &Result::arrays, "name → numpy array")
      .def_readonly("t", &Result::t, "time [s], the double the CSV log's text reads back to")
      .def_readonly("t_ns", &Result::t_ns, "time [ns], exact")
      .def_readonly("ticks", &Result::ticks)
      .def_readonly("faulted", &Result::faulted, "the run stopped on a fault (the arrays hold the log up to it)")
      .def_readonly("reason", &Result::reason)
      .def_readonly("wall_s", &Result::wall_s)
      .def("__getitem__", [](const Result& r, const std::string& k) -> py::object {
        if (k == "t") return r.t;
        if (!r.arrays.contains(k)) throw py::key_error("no logged signal '" + k + "'");
        return r.arrays[py::str(k)];
      })
      .def("__len__", [](const Result& r) { return py::len(r.t); })
      .def("__contains__", [](const Result& r, const std::string& k) { return k == "t" || r.arrays.contains(k); });
  py::class_<PyGraph>(m, "Graph")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::vector<std::string>&>(),
           py::arg("path"), py::arg("sets"), py::arg("plugin_paths"))
      .def("_run", &PyGraph::run, py::arg("duration"), py::arg("signals"))
      // tools/bench/bench_python.py: n runs of run()'s C++ part alone (build, run, log into
      // arrays, no Python objects), the baseline of the module's per-run overhead
      .def(
          "_time_native",
          [](PyGraph& g, int n, const std::optional<std::string>& duration,
             const std::optional<std::vector<std::string>>& signals) {
            const auto dur = duration_of(duration);
            auto first = g.take_fresh();
            py::gil_scoped_release nogil;
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < n; ++i) g.run_native(i == 0 ? std::move(first) : nullptr, dur, signals);
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          },
          py::arg("n"), py::arg("duration"), py::arg("signals"))
      .def_property_readonly("file", [](const PyGraph& g) { return g.spec().file; })
      .def_property_readonly("tick_ns", [](const PyGraph& g) { return g.spec().tick_ns; })
      .def_property_readonly("duration_ns", [](const PyGraph& g) { return g.spec().duration_ns; })
      .def_property_readonly("seed", [](const PyGraph& g) { return g.spec().seed; })
      .def_property_readonly("blocks", [](const PyGraph& g) {
        std::vector<std::pair<std::string, std::string>> b;
        for (const auto& s : g.spec().blocks) b.emplace_back(s.name, s.type);
        return b;
      });
}

}  // namespace pneuma::py_bind
