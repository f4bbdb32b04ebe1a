#include <iostream>

#include "commands.hpp"
#include "pneuma/base/version.hpp"

namespace {

const char* kUsage =
    "usage: pneuma COMMAND [ARGS] (pneuma COMMAND --help, or pneuma help COMMAND, for details)\n"
    "\n"
    "commands:\n"
    "  run GRAPH      run a graph in simulated time and log its signals\n"
    "  check GRAPH    validate a graph file; errors as FILE:LINE:COL: error: ...\n"
    "  blocks [TYPE]  list block types with ports, units, parameters, defaults, ranges\n"
    "  graph GRAPH    print the wired graph as Graphviz DOT, with the schedule order\n"
    "  swap BLOCK TYPE --socket S   hot-swap a block of a running graph\n"
    "  set BLOCK.PARAM=V... --socket S  change parameters of a running graph\n"
    "  status --socket S            blocks, libraries, tick counters of a running graph\n"
    "  new-plugin NAME [--dir D]    write an out-of-tree plugin project that builds as it is\n"
    "  test FILE...   run graph-level test files (expectations, golden logs, JUnit)\n"
#ifdef PNEUMA_HAVE_REPRODUCE
    "  reproduce      run the paper's cases, write figures, metrics.csv and REPORT.md\n"
#endif
    "  log convert|recover|info|graph   a run's log: CSV <-> MCAP, a cut recording, what it holds\n"
    "  sweep GRAPH    run a grid of overrides in parallel: a table of metrics per point and a figure\n"
    "  freqresp GRAPH the frequency response from an injection: gain, phase, coherence, margins, Bode figure\n"
#ifdef PNEUMA_HAVE_IDENTIFY
    "  identify       fit environment and Hammerstein models to logs (Ceres)\n"
#endif
#ifdef PNEUMA_HAVE_LIVE
    "  view LOG      the live page (plots, events) over a recorded log, in a browser\n"
#endif
    "\n"
    "exit codes: 0 ok, 1 runtime or validation error, 2 usage error\n";

using Command = int (*)(const pneuma::cli::Args&);

Command find_command(const std::string& name) {
  using namespace pneuma::cli;
  static const std::pair<const char*, Command> kCommands[] = {
      {"run", cmd_run},       {"check", cmd_check}, {"blocks", cmd_blocks}, {"graph", cmd_graph},
      {"swap", cmd_swap},     {"set", cmd_set},     {"status", cmd_status}, {"new-plugin", cmd_new_plugin},
      {"test", cmd_test},
      {"sweep", cmd_sweep},
      {"freqresp", cmd_freqresp},
      {"log", cmd_log},
#ifdef PNEUMA_HAVE_REPRODUCE
      {"reproduce", cmd_reproduce},
#endif
#ifdef PNEUMA_HAVE_IDENTIFY
      {"identify", cmd_identify},
#endif
#ifdef PNEUMA_HAVE_LIVE
      {"view", cmd_view},
#endif
  };
  for (const auto& [n, f] : kCommands)
    if (name == n) return f;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  std::string cmd = argv[1];
  pneuma::cli::Args args(argv + 2, argv + argc);
  if (cmd == "--version" || cmd == "version") {
    std::cout << "pneuma " << pneuma::kVersion << "\n";
    return 0;
  }
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    if (args.empty()) {
      std::cout << kUsage;
      return 0;
    }
    cmd = args[0];  // pneuma help COMMAND is pneuma COMMAND --help
    if (!find_command(cmd)) {
      std::cerr << "pneuma help: unknown command '" << cmd << "'\n\n" << kUsage;
      return 2;
    }
    args = {"--help"};
  }
  const Command run = find_command(cmd);
  if (!run) {
    std::cerr << "pneuma: unknown command '" << cmd << "'\n\n" << kUsage;
    return 2;
  }
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "pneuma " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
