// Fuzz target: the control socket's requests (core/services/control_requests.cpp, and the
// bounded JSON parser of core/base/json.cpp). An input is up to eight request lines, each
// handled as the server handles a line before it queues a swap: parse_control_request
// (JSON within the server's limits, "op", the fields of swap and set), then each change
// prepared against a graph built once (basic blocks: parameters from JSON values with
// units and ranges, a new type, the ports checked against the graph's) and retired, as
// the server retires a request it refuses. Nothing is committed, so every input meets the
// same graph. A change that names a library file is read but not prepared (preparing
// loads a copy of that file). Each line is also parsed with small limits (depth, values).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/swap.hpp"
#include "pneuma/services/control_server.hpp"

namespace {

constexpr const char* kGraph = R"(tick: 1ms
blocks:
  wave: {type: basic.sine, params: {amplitude: 1.5, frequency: 1Hz}}
  amp: {type: basic.gain, params: {k: 2}, inputs: {u: wave.y}}
  limit: {type: basic.saturation, params: {lower: -2, upper: 2}, inputs: {u: amp.y}}
  smooth: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: limit.y}}
  sampled: {type: basic.zoh, period: 20ms, inputs: {u: smooth.y}}
)";

pneuma::Graph& graph() {
  static const std::unique_ptr<pneuma::Graph> g = [] {
    pneuma::LoadOptions o;
    o.plugin_paths = {pneuma::fuzz::basic_plugin_dir().string()};
    return pneuma::Graph::from_text(kGraph, "<fuzz graph>", o);
  }();
  return *g;
}

void handle(std::string_view line) {
  using namespace pneuma;
  try {
    (void)parse_json(line, {.bytes = 4096, .depth = 6, .values = 64}, "the message");
  } catch (const std::exception& e) {
    fuzz::check_error(e, "parse_json");
  }
  ControlRequest r;
  try {
    r = parse_control_request(line);
  } catch (const std::exception& e) {
    fuzz::check_error(e, "parse_control_request");
    return;
  }
  if (r.op == "status") {
    if (!r.changes.empty()) fuzz::finding("a status request with changes");
    return;
  }
  if (r.op != "swap" && r.op != "set") fuzz::finding("parse_control_request accepted op '" + r.op + "'");
  if (r.changes.empty() || (r.op == "swap" && r.changes.size() != 1)) fuzz::finding(r.op + " with a wrong number of changes");
  for (const auto& ch : r.changes) {
    if (!ch.params.is_map()) fuzz::finding("the parameters of a change are not a map");
    (void)json_text(yaml_to_json(ch.params));  // as the answer shows them
    if (!ch.library.empty()) continue;
    Diagnostics d;
    std::unique_ptr<SwapPlan> plan;
    try {
      plan = graph().prepare_swap(ch.block, ch.type, ch.params, "", {"<request>", 1, 1}, d);
    } catch (const std::exception& e) {
      fuzz::check_error(e, "prepare_swap");
    }
    fuzz::check_diagnostics(d, "prepare_swap");
    if (!plan && d.empty()) fuzz::finding("prepare_swap refused without a diagnostic");
    if (plan) fuzz::note("prepared: " + plan->from + " to " + plan->to);
    graph().retire(std::move(plan));
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  graph();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view in(reinterpret_cast<const char*>(data), size);
  for (int n = 0; n < 8 && !in.empty(); ++n) {
    const std::size_t nl = in.find('\n');
    handle(in.substr(0, nl));
    in = nl == std::string_view::npos ? std::string_view() : in.substr(nl + 1);
  }
  return 0;
}
