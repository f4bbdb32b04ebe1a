#include "commands.hpp"

#include <unistd.h>

#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>
#include <optional>

#include "pneuma/core/control_server.hpp"
#include "pneuma/core/describe.hpp"
#include "pneuma/core/graph.hpp"
#include "pneuma/core/runner.hpp"
#include "pneuma/core/units.hpp"

namespace po = boost::program_options;

namespace pneuma::cli {

namespace {

struct Parsed {
  po::variables_map vm;
  bool help = false;
};

// Parses `args`; returns nullopt after printing a usage error (exit 2).
std::optional<Parsed> parse(const Args& args, po::options_description& opts, const char* positional,
                            const char* usage) {
  Parsed p;
  opts.add_options()("help,h", "show this help");
  po::positional_options_description pos;
  if (positional) pos.add(positional, 1);
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), p.vm);
    po::notify(p.vm);
  } catch (const po::error& e) {
    std::cerr << "pneuma: " << e.what() << "\n" << usage << "\n" << opts;
    return std::nullopt;
  }
  if (p.vm.count("help")) {
    std::cout << usage << "\n" << opts;
    p.help = true;
  }
  return p;
}

LoadOptions load_options(const po::variables_map& vm) {
  LoadOptions lo;
  if (vm.count("set")) lo.sets = vm["set"].as<std::vector<std::string>>();
  if (vm.count("plugin-path")) lo.plugin_paths = vm["plugin-path"].as<std::vector<std::string>>();
  return lo;
}

void add_graph_options(po::options_description& o) {
  o.add_options()("graph", po::value<std::string>(), "graph file (YAML)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override: BLOCK.PARAM=VALUE or KEY=VALUE (repeatable)")(
      "plugin-path", po::value<std::vector<std::string>>()->composing(), "extra folder to look for plugins in");
}

// Loads the graph or prints every diagnostic; nullptr means exit 1.
std::unique_ptr<Graph> load(const po::variables_map& vm) {
  try {
    return Graph::from_file(vm["graph"].as<std::string>(), load_options(vm));
  } catch (const GraphError& e) {
    e.diagnostics().print(std::cerr);
    std::cerr << e.diagnostics().size() << " error" << (e.diagnostics().size() == 1 ? "" : "s") << "\n";
  }
  return nullptr;
}

}  // namespace

int cmd_run(const Args& args) {
  const char* usage = "usage: pneuma run GRAPH [--duration S] [--set K=V]... [--log FILE] [--realtime | --pace] [--stats FILE]";
  po::options_description o("options");
  add_graph_options(o);
  o.add_options()("duration,d", po::value<std::string>(), "simulated time to run, e.g. 20s (overrides the graph)")(
      "log,l", po::value<std::string>(), "CSV log file (overrides log.file)")(
      "events", po::value<std::string>(), "events CSV (faults, stops); default: LOG with .events.csv")(
      "realtime", "run against the wall clock on a real-time thread (SCHED_FIFO, mlockall, affinity when permitted)")(
      "pace", "run the simulation paced to the wall clock (no real-time privileges asked)")(
      "priority", po::value<int>(), "SCHED_FIFO priority with --realtime (1-99; default: the graph's, 80)")(
      "cpu", po::value<int>(), "pin the real-time thread to this CPU")(
      "stats", po::value<std::string>(), "write timing statistics (JSON) to this file")(
      "socket", po::value<std::string>(), "control socket for live swap/set/status (overrides control_socket)")(
      "quiet,q", "no progress bar or summary");
  auto p = parse(args, o, "graph", usage);
  if (!p) return 2;
  if (p->help) return 0;
  if (!p->vm.count("graph")) {
    std::cerr << "pneuma run: missing GRAPH\n" << usage << "\n";
    return 2;
  }
  auto g = load(p->vm);
  if (!g) return 1;
  std::optional<std::int64_t> dur = g->spec().duration_ns;
  if (p->vm.count("duration")) {
    std::string why;
    dur = parse_duration_ns(p->vm["duration"].as<std::string>(), why);
    if (!dur || *dur < 0) {
      std::cerr << "pneuma run: --duration: " << (why.empty() ? "must not be negative" : why) << "\n";
      return 2;
    }
  }
  if (!dur) {
    std::cerr << g->spec().file << ":" << g->spec().tick_loc.line
              << ":1: error: no duration: add 'duration: 10s' to the graph or pass --duration\n";
    return 1;
  }
  Diagnostics d;
  RunOptions ro;
  ro.ticks = *dur / g->tick_ns();
  ro.columns = log_columns(*g, d);
  if (!d.empty()) {
    d.print(std::cerr);
    return 1;
  }
  const auto& ls = g->spec().log;
  ro.log_period_ticks = ls.period_ns ? ls.period_ns / g->tick_ns() : 1;
  if (ls.period_ns && (ls.period_ns % g->tick_ns() != 0)) {
    std::cerr << ls.period_loc.file << ":" << ls.period_loc.line << ":" << ls.period_loc.col
              << ": error: log period is not a whole multiple of the tick\n";
    return 1;
  }
  std::string file = p->vm.count("log") ? p->vm["log"].as<std::string>() : ls.file;
  std::unique_ptr<CsvSink> sink;
  if (!file.empty()) {
    sink = std::make_unique<CsvSink>(file);
    ro.sink = sink.get();
  }
  const bool quiet = p->vm.count("quiet") > 0;
  if (p->vm.count("realtime") && p->vm.count("pace")) {
    std::cerr << "pneuma run: --realtime and --pace exclude each other\n";
    return 2;
  }
  if (p->vm.count("realtime")) ro.pacing = Pacing::realtime;
  if (p->vm.count("pace")) ro.pacing = Pacing::pace;
  if (p->vm.count("priority")) {
    ro.priority = p->vm["priority"].as<int>();
    if (ro.priority < 1 || ro.priority > 99) {
      std::cerr << "pneuma run: --priority must be in [1, 99]\n";
      return 2;
    }
  }
  if (p->vm.count("cpu")) ro.cpu = p->vm["cpu"].as<int>();
  ro.progress = !quiet && isatty(STDERR_FILENO) && ro.pacing == Pacing::none;
  const std::string socket = p->vm.count("socket") ? p->vm["socket"].as<std::string>() : g->spec().control_socket;
  std::unique_ptr<ControlServer> server;
  if (!socket.empty()) {
    server = std::make_unique<ControlServer>(*g, socket);
    ro.control = server.get();
    if (!quiet) std::cerr << "control socket: " << socket << "\n";
  }
  install_stop_handlers();
  RunResult r = run_graph(*g, ro);
  std::string events = p->vm.count("events") ? p->vm["events"].as<std::string>() : "";
  if (events.empty() && !file.empty() && !r.events.empty())
    events = (file.size() > 4 && file.ends_with(".csv") ? file.substr(0, file.size() - 4) : file) + ".events.csv";
  if (!events.empty()) write_events(events, *g, r.events);
  if (ro.pacing != Pacing::none) {
    if (!quiet) std::cerr << r.timing.report();
    if (p->vm.count("stats")) {
      std::ofstream js(p->vm["stats"].as<std::string>());
      js << r.timing.json() << "\n";
    }
  }
  if (!quiet || r.faulted || r.interrupted) {
    const double sim = static_cast<double>(r.ticks) * g->tick_s();
    std::fprintf(stderr, "ran %lld ticks (%.3f s simulated) in %.3f s wall (%.0fx real time)", static_cast<long long>(r.ticks),
                 sim, r.wall_s, r.wall_s > 0 ? sim / r.wall_s : 0.0);
    if (sink) std::fprintf(stderr, "; log %s: %llu rows, %llu dropped", file.c_str(),
                           static_cast<unsigned long long>(r.rows), static_cast<unsigned long long>(r.dropped));
    std::fprintf(stderr, "\n");
  }
  if (r.faulted || r.interrupted) {
    std::cerr << "pneuma run: " << r.reason << "; the graph went to its safe state"
              << (events.empty() ? "" : " (events: " + events + ")") << "\n";
    return 1;
  }
  if (r.dropped) {
    std::cerr << "pneuma run: error: " << r.dropped << " log rows could not be written\n";
    return 1;
  }
  return 0;
}

namespace {

// Sends one request to a running graph; exit 0 when it answered ok.
int send(const std::string& socket, const std::string& line) {
  const std::string answer = control_request(socket, line);
  const bool ok = answer.rfind("ok", 0) == 0;
  (ok ? std::cout : std::cerr) << answer << "\n";
  return ok ? 0 : 1;
}

}  // namespace

int cmd_swap(const Args& args) {
  const char* usage =
      "usage: pneuma swap --socket S BLOCK TYPE [--set K=V]... [--library PATH]\n"
      "  replace BLOCK of a running graph by a new instance of TYPE (LIB.TYPE), between two ticks";
  po::options_description o("options");
  o.add_options()("socket,s", po::value<std::string>(), "control socket of the run")(
      "block", po::value<std::string>(), "block to replace")("type", po::value<std::string>(), "new LIB.TYPE")(
      "set", po::value<std::vector<std::string>>()->composing(), "parameter of the new block: K=V (repeatable)")(
      "library", po::value<std::string>(), "load TYPE from this (rebuilt) library file");
  Parsed p;
  o.add_options()("help,h", "show this help");
  po::positional_options_description pos;
  pos.add("block", 1).add("type", 1);
  try {
    po::store(po::command_line_parser(args).options(o).positional(pos).run(), p.vm);
    po::notify(p.vm);
  } catch (const po::error& e) {
    std::cerr << "pneuma swap: " << e.what() << "\n" << usage << "\n" << o;
    return 2;
  }
  if (p.vm.count("help")) {
    std::cout << usage << "\n" << o;
    return 0;
  }
  if (!p.vm.count("socket") || !p.vm.count("block") || !p.vm.count("type")) {
    std::cerr << usage << "\n";
    return 2;
  }
  std::string line = "swap " + p.vm["block"].as<std::string>() + " " + p.vm["type"].as<std::string>();
  if (p.vm.count("set"))
    for (const auto& kv : p.vm["set"].as<std::vector<std::string>>()) line += " " + kv;
  if (p.vm.count("library")) line += " library=" + p.vm["library"].as<std::string>();
  return send(p.vm["socket"].as<std::string>(), line);
}

int cmd_set(const Args& args) {
  const char* usage = "usage: pneuma set --socket S BLOCK.PARAM=VALUE...\n  change parameters of a running block (state kept)";
  po::options_description o("options");
  o.add_options()("socket,s", po::value<std::string>(), "control socket of the run")(
      "assign", po::value<std::vector<std::string>>()->composing(), "BLOCK.PARAM=VALUE");
  po::positional_options_description pos;
  pos.add("assign", -1);
  Parsed p;
  o.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(o).positional(pos).run(), p.vm);
    po::notify(p.vm);
  } catch (const po::error& e) {
    std::cerr << "pneuma set: " << e.what() << "\n" << usage << "\n" << o;
    return 2;
  }
  if (p.vm.count("help")) {
    std::cout << usage << "\n" << o;
    return 0;
  }
  if (!p.vm.count("socket") || !p.vm.count("assign")) {
    std::cerr << usage << "\n";
    return 2;
  }
  std::string line = "set";
  for (const auto& a : p.vm["assign"].as<std::vector<std::string>>()) line += " " + a;
  return send(p.vm["socket"].as<std::string>(), line);
}

int cmd_status(const Args& args) {
  const char* usage = "usage: pneuma status --socket S\n  blocks, types, library versions and tick counters of a running graph";
  po::options_description o("options");
  o.add_options()("socket,s", po::value<std::string>(), "control socket of the run");
  auto p = parse(args, o, nullptr, usage);
  if (!p) return 2;
  if (p->help) return 0;
  if (!p->vm.count("socket")) {
    std::cerr << usage << "\n";
    return 2;
  }
  return send(p->vm["socket"].as<std::string>(), "status");
}

int cmd_check(const Args& args) {
  const char* usage = "usage: pneuma check GRAPH [--set K=V]...";
  po::options_description o("options");
  add_graph_options(o);
  auto p = parse(args, o, "graph", usage);
  if (!p) return 2;
  if (p->help) return 0;
  if (!p->vm.count("graph")) {
    std::cerr << "pneuma check: missing GRAPH\n" << usage << "\n";
    return 2;
  }
  auto g = load(p->vm);
  if (!g) return 1;
  Diagnostics d;
  log_columns(*g, d);
  if (!d.empty()) {
    d.print(std::cerr);
    return 1;
  }
  std::cout << g->spec().file << ": ok: " << g->blocks().size() << " blocks, tick " << format_duration(g->tick_ns())
            << ", schedule:";
  for (int b : g->schedule()) std::cout << " " << g->blocks()[b].name;
  std::cout << "\n";
  return 0;
}

int cmd_blocks(const Args& args) {
  const char* usage = "usage: pneuma blocks [TYPE] [--plugin-path DIR]...";
  po::options_description o("options");
  o.add_options()("type", po::value<std::string>(), "LIBRARY.TYPE to describe (default: all)")(
      "plugin-path", po::value<std::vector<std::string>>()->composing(), "extra folder to look for plugins in");
  auto p = parse(args, o, "type", usage);
  if (!p) return 2;
  if (p->help) return 0;
  std::vector<std::string> paths;
  if (p->vm.count("plugin-path")) paths = p->vm["plugin-path"].as<std::vector<std::string>>();
  PluginLoader loader(paths);
  std::vector<std::string> errors;
  auto libs = loader.load_all(&errors);
  for (const auto& e : errors) std::cerr << "pneuma blocks: warning: " << e << "\n";
  const std::string want = p->vm.count("type") ? p->vm["type"].as<std::string>() : "";
  bool found = false;
  for (PluginLibrary* lib : libs)
    for (const auto& t : lib->types()) {
      const std::string full = lib->name() + "." + t.name;
      if (!want.empty() && want != full && want != lib->name()) continue;
      found = true;
      print_description(std::cout, describe_type(*lib, t));
      std::cout << "\n";
    }
  if (!found) {
    if (want.empty()) std::cerr << "pneuma blocks: error: no plugins found in the search path\n";
    else std::cerr << "pneuma blocks: error: unknown block type '" << want << "'\n";
    return 1;
  }
  return 0;
}

int cmd_graph(const Args& args) {
  const char* usage = "usage: pneuma graph GRAPH [--set K=V]... > graph.dot";
  po::options_description o("options");
  add_graph_options(o);
  auto p = parse(args, o, "graph", usage);
  if (!p) return 2;
  if (p->help) return 0;
  if (!p->vm.count("graph")) {
    std::cerr << "pneuma graph: missing GRAPH\n" << usage << "\n";
    return 2;
  }
  auto g = load(p->vm);
  if (!g) return 1;
  print_dot(std::cout, *g);
  return 0;
}

}  // namespace pneuma::cli
