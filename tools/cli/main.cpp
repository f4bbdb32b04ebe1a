#include <cstring>
#include <iostream>

#include "commands.hpp"

namespace {

const char* kUsage =
    "usage: pneuma COMMAND [ARGS] (pneuma COMMAND --help for details)\n"
    "\n"
    "commands:\n"
    "  run GRAPH      run a graph in simulated time and log its signals\n"
    "  check GRAPH    validate a graph file; errors as FILE:LINE:COL: error: ...\n"
    "  blocks [TYPE]  list block types with ports, units, parameters, defaults, ranges\n"
    "  graph GRAPH    print the wired graph as Graphviz DOT, with the schedule order\n"
    "  swap BLOCK TYPE --socket S   hot-swap a block of a running graph\n"
    "  set BLOCK.PARAM=V --socket S change a parameter of a running graph\n"
    "  status --socket S            blocks, libraries, tick counters of a running graph\n"
#ifdef PNEUMA_HAVE_REPRODUCE
    "  reproduce      run the paper's cases, write figures, metrics.csv and REPORT.md\n"
#endif
#ifdef PNEUMA_HAVE_IDENTIFY
    "  identify       fit environment and Hammerstein models to logs (Ceres)\n"
#endif
    "\n"
    "exit codes: 0 ok, 1 runtime or validation error, 2 usage error\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = argv[1];
  pneuma::cli::Args args(argv + 2, argv + argc);
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "pneuma 0.1.0\n";
    return 0;
  }
  try {
    if (cmd == "run") return pneuma::cli::cmd_run(args);
    if (cmd == "check") return pneuma::cli::cmd_check(args);
    if (cmd == "blocks") return pneuma::cli::cmd_blocks(args);
    if (cmd == "graph") return pneuma::cli::cmd_graph(args);
    if (cmd == "swap") return pneuma::cli::cmd_swap(args);
    if (cmd == "set") return pneuma::cli::cmd_set(args);
    if (cmd == "status") return pneuma::cli::cmd_status(args);
#ifdef PNEUMA_HAVE_REPRODUCE
    if (cmd == "reproduce") return pneuma::cli::cmd_reproduce(args);
#endif
#ifdef PNEUMA_HAVE_IDENTIFY
    if (cmd == "identify") return pneuma::cli::cmd_identify(args);
#endif
  } catch (const std::exception& e) {
    std::cerr << "pneuma " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "pneuma: unknown command '" << cmd << "'\n\n" << kUsage;
  return 2;
}
