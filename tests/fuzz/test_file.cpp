// Fuzz target: the test files of `pneuma test` (tools/graphtest/testfile.cpp). An input is
// a test file with the files it names (fuzz_support.hpp: "#%file NAME" starts another
// file, e.g. the graph of `graph: NAME` or an include of a test file that is a graph),
// read by read_test_file; then each case's graph (at most four cases) is read and built as
// `pneuma test` loads it, with the case's overrides (a matrix's values among them) and, for
// a test file that is a graph, the test keys as the tool's own. The run itself is not
// fuzzed: it is the graph's and the runner's, not the file's.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "pneuma/runtime/graph.hpp"
#include "testfile.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pneuma::fuzz::basic_plugin_dir();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pneuma;
  const fuzz::Parts parts = fuzz::split({reinterpret_cast<const char*>(data), size}, "test.yaml");
  const auto dir = fuzz::temp_dir() / "in";
  fuzz::write_parts(dir, parts);
  Diagnostics d;
  std::vector<graphtest::TestCase> cases;
  try {
    cases = graphtest::read_test_file((dir / "test.yaml").string(), d);
  } catch (const std::exception& e) {
    fuzz::check_error(e, "read_test_file");
    return 0;
  }
  fuzz::check_diagnostics(d, "read_test_file");
  if (!d.empty()) {
    if (!cases.empty()) fuzz::finding("read_test_file returned cases beside its errors");
    return 0;
  }
  if (cases.empty()) fuzz::finding("read_test_file returned no case and no error");
  fuzz::note("read_test_file: " + std::to_string(cases.size()) + " cases");
  for (std::size_t i = 0; i < cases.size() && i < 4; ++i) {
    const auto& tc = cases[i];
    if (tc.expect.empty()) fuzz::finding("a case without expectations");
    // only the graphs of the input (a path outside the folder is the file system's, not the input's)
    if (std::filesystem::path(tc.graph).parent_path() != dir) continue;
    LoadOptions lo;
    lo.sets = tc.sets;
    if (tc.self_graph) lo.foreign_keys = {"set", "expect", "golden", "matrix"};
    Diagnostics gd;
    GraphSpec spec;
    try {
      spec = read_graph_file(tc.graph, lo, gd);
    } catch (const std::exception& e) {
      fuzz::check_error(e, "read_graph_file");
      continue;
    }
    fuzz::check_diagnostics(gd, "read_graph_file");
    if (!gd.empty()) continue;
    Diagnostics bd;
    fuzz::build_graph(std::move(spec), bd, "Graph::build");
  }
  return 0;
}
