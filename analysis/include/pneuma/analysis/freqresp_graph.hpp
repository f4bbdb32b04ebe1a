// The frequency response of a graph, measured as on a bench: an excitation added at an
// input (the graph file is not edited: the injection is a set of overrides), the graph
// simulated, the responses estimated from the logged signals.
//
// The input BLOCK.PORT that read SRC reads SRC + d instead, through two blocks the tool
// adds (an excitation.* block playing d, a basic.sum). Then:
// - every measured signal y gives y/d (an injection at a reference: the closed-loop
//   response; anywhere else, the response from that point);
// - when SRC is a signal (the injection breaks a loop there), the loop gain at that point
//   with e = SRC and v = SRC + d: L = −S_de/S_dv, S = 1/(1+L), T = L/(1+L), and L's
//   crossover and margins and T's −3 dB bandwidth.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"
#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/margins.hpp"

namespace pneuma::analysis {

struct FreqRespOptions {
  std::string graph;                      ///< file
  std::vector<std::string> sets;          ///< --set overrides, before the injection's
  std::vector<std::string> plugin_paths;
  std::string inject;                     ///< "BLOCK.INPUT": a scalar input, wired or constant
  std::vector<std::string> measure;       ///< signals whose response to d is wanted
  std::string excitation = "multisine";   ///< multisine | log_chirp | stepped_sine
  double amplitude = 0.0;                 ///< peak of d, in the input's unit (the plant may be nonlinear)
  double f_min_hz = 0.0, f_max_hz = 0.0;  ///< the band
  std::size_t lines = 30;                 ///< multisine lines, stepped-sine steps (log-spaced)
  std::size_t periods = 8;                ///< multisine periods, chirp sweeps averaged
  double start_s = 2.0;                   ///< the graph runs this long before d starts (the loop settles)
  double coherence_min = 0.9;             ///< points below are not used for crossovers and margins
};

struct FreqRespCurve {
  std::string name;  ///< "L", "S", "T", or "SIGNAL/d"
  FrequencyResponse response;
  std::optional<Bandwidth> bandwidth;  ///< of T and of the measured responses
  std::optional<ResonancePeak> peak;
};

struct FreqRespResult {
  std::vector<FreqRespCurve> curves;  ///< L, S, T first when the injection breaks a loop
  std::optional<Margins> margins;     ///< of L
  ExcitationSummary excitation;
  std::string injected;               ///< "BLOCK.INPUT (SRC + d)"
  std::vector<std::string> sets;      ///< the overrides that placed the injection
  double duration_s = 0.0;            ///< simulated
  bool faulted = false;
  std::string reason;
};

/// Measures; throws GraphError for the graph's errors, std::invalid_argument for the
/// options', std::runtime_error when the run faulted before the record ended.
FreqRespResult measure_freqresp(const FreqRespOptions& o);

/// The measurement's summary as JSON text (freqresp.json, Python's pneuma.freqresp()): the
/// excitation and its amplitude, the loop gain's crossover and margins and T's bandwidth
/// (report.hpp's summary), the graph, the injection and its overrides, each curve's
/// bandwidth and peak.
std::string freqresp_summary_json(const FreqRespOptions& o, const FreqRespResult& r);

}  // namespace pneuma::analysis
