// Fuzz target: the graph loader. An input is a graph file with its includes and --set
// overrides (fuzz_support.hpp: "#%file NAME" starts an include, "#%set K=V" is an override),
// written into a private folder and read as `pneuma check` reads it: read_graph_file
// (YAML, includes, overrides, every section), then, when that found no error, the graph
// built with the basic plugin (parameters with units and ranges, inputs, the schedule, the
// log's signals, roles, scheduled swaps). Every error must be a located diagnostic.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/graph_spec.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pneuma::fuzz::basic_plugin_dir();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pneuma;
  const fuzz::Parts parts = fuzz::split({reinterpret_cast<const char*>(data), size}, "graph.yaml");
  const auto dir = fuzz::temp_dir() / "in";
  fuzz::write_parts(dir, parts);
  LoadOptions opts;
  opts.sets = parts.sets;
  Diagnostics d;
  GraphSpec spec;
  try {
    spec = read_graph_file((dir / "graph.yaml").string(), opts, d);
  } catch (const std::exception& e) {
    fuzz::check_error(e, "read_graph_file");
    return 0;
  }
  fuzz::check_diagnostics(d, "read_graph_file");
  if (!d.empty()) return 0;
  Diagnostics bd;
  if (auto g = fuzz::build_graph(std::move(spec), bd, "Graph::build")) {
    std::string why;
    g->signals("all", why);  // what --log all would log
  }
  return 0;
}
