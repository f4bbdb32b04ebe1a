#include "graph_fixture.hpp"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pneuma::testing {

const std::vector<double>& Run::column(const std::string& name) const {
  auto it = columns.find(name);
  if (it == columns.end()) {
    std::string have;
    for (const auto& [k, v] : columns) have += (have.empty() ? "" : ", ") + k;
    throw std::out_of_range("no logged column '" + name + "'; logged: " + have);
  }
  return it->second;
}

double Run::at(const std::string& name, double t_s) const {
  const auto& c = column(name);
  std::size_t best = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::abs(t[i] - t_s) < std::abs(t[best] - t_s)) best = i;
  return c.at(best);
}

LoadOptions test_options(LoadOptions o) {
  o.plugin_paths.insert(o.plugin_paths.begin(), PNEUMA_PLUGIN_DIR);
  return o;
}

std::unique_ptr<Graph> load_yaml(const std::string& text, LoadOptions o) {
  return Graph::from_text(text, "<test>", test_options(std::move(o)));
}

Run run_graph(Graph& g, double seconds) {
  Run r;
  std::int64_t ticks = 0;
  if (seconds > 0) ticks = static_cast<std::int64_t>(std::llround(seconds / g.tick_s()));
  else if (g.spec().duration_ns) ticks = *g.spec().duration_ns / g.tick_ns();
  else throw std::invalid_argument("the graph has no duration and none was given");
  Diagnostics d;
  MemorySink sink;
  RunOptions ro;
  ro.ticks = ticks;
  ro.columns = log_columns(g, d);
  if (!d.empty()) throw GraphError(std::move(d));
  ro.log_period_ticks = g.spec().log.period_ns ? g.spec().log.period_ns / g.tick_ns() : 1;
  ro.sink = &sink;
  r.result = pneuma::run_graph(g, ro);
  r.t = std::move(sink.t);
  for (std::size_t i = 0; i < sink.names.size(); ++i) r.columns[sink.names[i]] = std::move(sink.columns[i]);
  return r;
}

Run run_yaml(const std::string& text, double seconds, LoadOptions o) {
  auto g = load_yaml(text, std::move(o));
  return run_graph(*g, seconds);
}

Run run_file(const std::string& path, double seconds, LoadOptions o) {
  auto g = Graph::from_file(path, test_options(std::move(o)));
  return run_graph(*g, seconds);
}

CliResult pneuma_cmd(const std::string& args) {
  const std::string cmd = std::string(PNEUMA_BINARY_DIR) + "/bin/pneuma " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::vector<Diagnostic> check_yaml(const std::string& text, LoadOptions o) {
  try {
    auto g = load_yaml(text, std::move(o));
    Diagnostics d;
    log_columns(*g, d);
    return d.list();
  } catch (const GraphError& e) {
    return e.diagnostics().list();
  }
}

std::vector<Diagnostic> check_file(const std::string& path, LoadOptions o) {
  try {
    auto g = Graph::from_file(path, test_options(std::move(o)));
    Diagnostics d;
    log_columns(*g, d);
    return d.list();
  } catch (const GraphError& e) {
    return e.diagnostics().list();
  }
}

}  // namespace pneuma::testing
