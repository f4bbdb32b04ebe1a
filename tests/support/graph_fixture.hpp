// Graph-level test support: load a YAML graph (text or file), run it, get the logged
// signals back as columns.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pneuma/core/graph.hpp"
#include "pneuma/core/logger.hpp"
#include "pneuma/core/runner.hpp"

namespace pneuma::testing {

struct Run {
  std::vector<double> t;
  std::map<std::string, std::vector<double>> columns;
  RunResult result;
  /// Throws std::out_of_range naming the column when it was not logged.
  const std::vector<double>& column(const std::string& name) const;
  /// Value of a column at the sample nearest to time t_s.
  double at(const std::string& name, double t_s) const;
};

/// The plugin folder of this build (tests do not rely on the environment).
LoadOptions test_options(LoadOptions o = {});

/// Loads a graph from text; throws GraphError listing the diagnostics.
std::unique_ptr<Graph> load_yaml(const std::string& text, LoadOptions o = {});

/// Loads and runs `text` for its duration (or `seconds` when > 0), logging what its
/// log section names (default: every output).
Run run_yaml(const std::string& text, double seconds = 0.0, LoadOptions o = {});
Run run_file(const std::string& path, double seconds = 0.0, LoadOptions o = {});
Run run_graph(Graph& g, double seconds);

/// `build/bin/pneuma ARGS` as a user runs it: exit code and stdout + stderr.
struct CliResult {
  int code = -1;
  std::string out;
};
CliResult pneuma_cmd(const std::string& args);

/// The diagnostics of loading `text` ("line:col: message" strings; empty = valid).
std::vector<Diagnostic> check_yaml(const std::string& text, LoadOptions o = {});
std::vector<Diagnostic> check_file(const std::string& path, LoadOptions o = {});

}  // namespace pneuma::testing
