#include "pneuma/analysis/freqresp_graph.hpp"

#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>

#include "pneuma/analysis/freqresp/excitation.hpp"
#include "pneuma/analysis/freqresp/loop_break.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"
#include "pneuma/analysis/freqresp/report.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/base/text.hpp"
#include "pneuma/analysis/freqresp/sine_correlation.hpp"
#include "pneuma/analysis/simulate.hpp"
#include "pneuma/runtime/graph.hpp"
#include "pneuma/runtime/graph_spec.hpp"

namespace pneuma::analysis {

namespace {

std::string unused_name(const GraphSpec& s, const std::string& base) {
  for (int i = 0;; ++i) {
    const std::string n = i == 0 ? base : base + std::to_string(i);
    bool taken = false;
    for (const auto& b : s.blocks) taken = taken || b.name == n;
    if (!taken) return n;
  }
}

std::size_t pow2_at_least(double n) {
  std::size_t p = 4;
  while (static_cast<double>(p) < n) p *= 2;
  return p;
}

/// The excitation the options ask for, at sample period T, and its parameters as a graph
/// writes them (the block builds the same generator from them).
struct Planned {
  Excitation excitation;
  std::string kind, params;
};

Planned plan_excitation(const FreqRespOptions& o, double T) {
  const double nyquist = 0.5 / T;
  if (!(o.f_min_hz > 0.0 && o.f_min_hz < o.f_max_hz && o.f_max_hz < nyquist))
    throw std::invalid_argument("--band " + format_shortest(o.f_min_hz) + ":" + format_shortest(o.f_max_hz) +
                                " Hz: expected 0 < f_min < f_max < Nyquist = " + format_shortest(nyquist) + " Hz (tick " + format_shortest(T) + " s)");
  if (!(o.amplitude > 0.0 && std::isfinite(o.amplitude)))
    throw std::invalid_argument("--amplitude " + format_shortest(o.amplitude) + ": expected a positive number (the peak of the injection)");
  if (o.lines < 1) throw std::invalid_argument("--lines: expected at least 1");
  if (o.excitation == "multisine") {
    MultisineSpec s;
    s.f_min_hz = o.f_min_hz;
    s.f_max_hz = o.f_max_hz;
    s.lines = o.lines;
    s.period_samples = pow2_at_least(2.0 / (o.f_min_hz * T));  // bins at most f_min/2 apart
    s.amplitude = o.amplitude;
    s.periods = o.periods;
    s.settle_periods = 1;
    s.crest_iterations = 100;
    const std::string p = "{f_min: " + format_shortest(s.f_min_hz) + ", f_max: " + format_shortest(s.f_max_hz) + ", lines: " + std::to_string(s.lines) +
                          ", period_samples: " + std::to_string(s.period_samples) + ", amplitude: " + format_shortest(s.amplitude) +
                          ", periods: " + std::to_string(s.periods) + ", settle_periods: 1, crest_iterations: 100";
    return {Excitation(Multisine(s, T)), "multisine", p};
  }
  if (o.excitation == "log_chirp") {
    LogChirpSpec s;
    s.f_min_hz = o.f_min_hz;
    s.f_max_hz = o.f_max_hz;
    s.duration_s = std::max(20.0 / o.f_min_hz, 10.0);  // a few decades, slow enough for the settle
    s.amplitude = o.amplitude;
    s.rest_s = 0.0;
    s.repeats = o.periods + 1;
    s.settle_blocks = 1;
    const std::string p = "{f_min: " + format_shortest(s.f_min_hz) + ", f_max: " + format_shortest(s.f_max_hz) + ", duration: " + format_shortest(s.duration_s) +
                          ", amplitude: " + format_shortest(s.amplitude) + ", rest: 0, repeats: " + std::to_string(s.repeats) +
                          ", settle_blocks: 1";
    return {Excitation(LogChirp(s, T)), "log_chirp", p};
  }
  if (o.excitation == "stepped_sine") {
    SteppedSineSpec s;
    for (std::size_t i = 0; i < o.lines; ++i)
      s.f_hz.push_back(o.lines == 1 ? o.f_min_hz
                                    : o.f_min_hz * std::pow(o.f_max_hz / o.f_min_hz, static_cast<double>(i) /
                                                                                       static_cast<double>(o.lines - 1)));
    s.amplitude = o.amplitude;
    s.settle_s = 1.0;
    s.cycles = 10;
    std::string fs;
    for (double f : s.f_hz) fs += (fs.empty() ? "" : ", ") + format_shortest(f);
    const std::string p = "{frequencies: [" + fs + "], amplitude: " + format_shortest(s.amplitude) + ", settle: 1, cycles: 10";
    return {Excitation(SteppedSine(s, T)), "stepped_sine", p};
  }
  throw std::invalid_argument("--excitation '" + o.excitation + "': expected multisine, log_chirp or stepped_sine");
}

/// BLOCK.INPUT of the graph: its block spec and what it reads (a signal "B.P", or a constant).
const YNode* injected_input(const GraphSpec& s, const std::string& inject, std::string& block, std::string& port) {
  const auto dot = inject.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == inject.size() || inject.find('[') != std::string::npos)
    throw std::invalid_argument("--inject '" + inject + "': expected BLOCK.INPUT, a scalar input of a block");
  block = inject.substr(0, dot);
  port = inject.substr(dot + 1);
  for (const auto& b : s.blocks) {
    if (b.name != block) continue;
    const YNode* v = b.inputs.is_map() ? b.inputs.find(port) : nullptr;
    if (v == nullptr) {
      std::string have;
      if (b.inputs.is_map())
        for (const auto& [k, _] : b.inputs.map) have += (have.empty() ? "" : ", ") + k.scalar;
      Diagnostics d;
      d.error(b.loc, "--inject '" + inject + "': block '" + block + "' has no input '" + port +
                         "' wired or set in the graph (its inputs: " + (have.empty() ? "none" : have) +
                         "); the injection is added where an input reads a signal or a constant");
      throw GraphError(std::move(d));
    }
    if (!v->is_scalar())
      throw std::invalid_argument("--inject '" + inject + "': the input reads a vector; inject into a scalar input");
    return v;
  }
  Diagnostics d;
  d.error({s.file, 1, 1}, "--inject '" + inject + "': no block '" + block + "' in the graph");
  throw GraphError(std::move(d));
}

std::span<const double> tail(std::span<const double> x, std::size_t from) { return x.subspan(std::min(from, x.size())); }

}  // namespace

FreqRespResult measure_freqresp(const FreqRespOptions& o) {
  LoadOptions lo;
  lo.sets = o.sets;
  lo.plugin_paths = o.plugin_paths;
  Diagnostics d;
  GraphSpec spec = read_graph_file(o.graph, lo, d);
  if (!d.empty()) throw GraphError(std::move(d));
  const double T = static_cast<double>(spec.tick_ns) / 1e9;
  std::string block, port;
  const YNode* src = injected_input(spec, o.inject, block, port);
  Planned plan = plan_excitation(o, T);
  if (!(o.start_s >= 0.0)) throw std::invalid_argument("--start: expected a time of at least 0 s");
  const auto start = static_cast<std::size_t>(std::llround(o.start_s / T));
  const std::string exc = unused_name(spec, "freqresp_d"), sum = unused_name(spec, "freqresp_v");
  // a source "B.P" is a signal (the loop is broken there); a number is a constant (a reference)
  const std::string source = src->scalar;
  char* end = nullptr;
  std::strtod(source.c_str(), &end);
  const bool constant = !source.empty() && end != nullptr && *end == '\0';
  FreqRespResult r;
  r.sets = {"blocks." + exc + ".type=excitation." + plan.kind,
            "blocks." + exc + ".params=" + plan.params + ", start: " + format_shortest(static_cast<double>(start) * T) + "}",
            "blocks." + sum + ".type=basic.sum",
            "blocks." + sum + ".inputs={u1: " + source + ", u2: " + exc + ".y}",
            "blocks." + block + ".inputs." + port + "=" + sum + ".y"};
  r.injected = o.inject + " (" + source + " + d)";
  lo.sets.insert(lo.sets.end(), r.sets.begin(), r.sets.end());
  auto g = Graph::from_file(o.graph, lo);
  const std::size_t n = start + excitation_samples(plan.excitation);
  r.duration_s = static_cast<double>(n) * T;
  std::vector<std::string> names = {exc + ".y", sum + ".y"};
  if (!constant) names.push_back(source);
  for (const auto& m : o.measure) names.push_back(m);
  auto cols = resolve_signals(*g, names);
  if (cols.size() != names.size())
    throw std::invalid_argument("--measure: every signal is one scalar (name an element of a vector: BLOCK.PORT[i])");
  auto run = run_into_arrays(*g, std::move(cols), static_cast<std::int64_t>(n), 1);
  r.faulted = run.result.faulted || run.result.interrupted;
  r.reason = run.result.reason;
  if (r.faulted && run.result.ticks < static_cast<std::int64_t>(n))
    throw std::runtime_error("the run stopped before the record ended: " + r.reason);
  std::vector<std::span<const double>> x;  // the record's n samples of each column, where the sink holds them
  for (const auto& c : run.sink->cols) x.push_back(std::span<const double>(c.real).first(std::min(c.real.size(), n)));
  const auto dv = x[0];
  const auto vv = x[1];
  const std::size_t first_measured = constant ? 2 : 3;
  r.excitation = describe(plan.excitation);
  auto add = [&](std::string name, FrequencyResponse fr, bool closed) {
    FreqRespCurve c{std::move(name), std::move(fr), std::nullopt, std::nullopt};
    if (closed) {  // too few coherent points: said, not thrown (the other curves may be fine)
      try {
        c.bandwidth = bandwidth_3db(c.response, o.coherence_min);
      } catch (const std::invalid_argument& e) {
        c.bandwidth = Bandwidth{.f_hz = std::nullopt, .note = e.what()};
      }
      try {
        c.peak = resonance_peak(c.response, o.coherence_min);
      } catch (const std::invalid_argument&) {
      }
    }
    r.curves.push_back(std::move(c));
  };
  if (const auto* st = std::get_if<SteppedSine>(&plan.excitation)) {
    if (!constant) {
      auto lb = loop_break_stepped(*st, tail(dv, start), tail(x[2], start), tail(vv, start));
      add("L", lb.loop_gain, false);
      add("S", lb.sensitivity, false);
      add("T", lb.complementary, true);
    }
    for (std::size_t i = first_measured; i < x.size(); ++i)
      add(names[i] + "/d", stepped_sine_response(*st, tail(dv, start), tail(x[i], start)).response, true);
  } else {
    PeriodicLayout layout = std::holds_alternative<Multisine>(plan.excitation)
                                ? std::get<Multisine>(plan.excitation).layout()
                                : std::get<LogChirp>(plan.excitation).layout();
    layout.first_sample = start;
    if (!constant) {
      auto lb = loop_break_periodic(dv, x[2], vv, layout, T);
      add("L", lb.loop_gain, false);
      add("S", lb.sensitivity, false);
      add("T", lb.complementary, true);
    }
    for (std::size_t i = first_measured; i < x.size(); ++i)
      add(names[i] + "/d", periodic_response(dv, x[i], layout, T).response, true);
  }
  if (!constant) {
    try {
      r.margins = loop_margins(r.curves[0].response, {.coherence_min = o.coherence_min});
    } catch (const std::invalid_argument& e) {
      r.margins = Margins{};
      r.margins->phase_margin_note = r.margins->gain_margin_note = e.what();
    }
  }
  return r;
}

std::string freqresp_summary_json(const FreqRespOptions& o, const FreqRespResult& r) {
  Summary loop{.title = o.graph + ": " + r.injected, .excitation = r.excitation, .margins = r.margins,
               .bandwidth = std::nullopt, .peak = std::nullopt, .coherence_min = o.coherence_min};
  for (const auto& c : r.curves)
    if (c.name == "T") loop.bandwidth = c.bandwidth;
  Json j = parse_json(summary_json(loop), {}, "the summary");
  j["graph"] = o.graph;
  j["injected"] = r.injected;
  j["overrides"] = r.sets;
  j["duration_s"] = r.duration_s;
  Json responses = Json::array();
  for (const auto& c : r.curves) {
    Json x = {{"name", c.name}};
    if (c.bandwidth) {
      x["bandwidth_hz"] = c.bandwidth->f_hz ? Json(*c.bandwidth->f_hz) : Json();
      if (!c.bandwidth->f_hz) x["bandwidth_note"] = c.bandwidth->note;
      x["low_frequency_gain"] = c.bandwidth->reference_gain;
    }
    if (c.peak && c.peak->f_hz) x["peak"] = {{"f_hz", *c.peak->f_hz}, {"gain_db", c.peak->gain_db}};
    responses.push_back(std::move(x));
  }
  j["responses"] = std::move(responses);
  return j.dump(2) + "\n";
}

}  // namespace pneuma::analysis
