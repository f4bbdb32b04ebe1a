// Outputs: a Bode CSV (one row per frequency, four columns per named response), a JSON summary
// of an experiment, and a gnuplot script drawing gain, phase and coherence against log f.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"
#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/margins.hpp"

namespace pneuma::analysis {

struct NamedResponse {
  std::string name;  ///< column prefix; empty for a single unnamed response
  const FrequencyResponse* response;
};

struct CsvOptions {
  double coherence_min = 0.9;  ///< reliable points for phase unwrapping
  double first_phase_max_deg = 90.0;
};

/// Columns f_hz, omega_rad_s, then per response [name_]gain, [name_]gain_db, [name_]phase_deg
/// (unwrapped), [name_]coherence ("nan" where the response has none). All responses must share
/// the first one's frequency grid; throws std::invalid_argument otherwise.
std::string bode_csv(std::span<const NamedResponse> responses, const CsvOptions& options = {});
void write_bode_csv(const std::filesystem::path& path, std::span<const NamedResponse> responses,
                    const CsvOptions& options = {});

struct Summary {
  std::string title;
  ExcitationSummary excitation;
  std::optional<Margins> margins;          ///< of the loop gain, when measured
  std::optional<Bandwidth> bandwidth;      ///< of the closed loop, when measured
  std::optional<ResonancePeak> peak;
  double coherence_min = 0.9;
};

/// JSON text: band, excitation and amplitude, crossover (rad/s and Hz), phase margin (deg),
/// gain margin (dB), bandwidth, peak; a missing quantity is null with a "…_note" beside it.
std::string summary_json(const Summary& summary);
void write_summary_json(const std::filesystem::path& path, const Summary& summary);

struct PlotOptions {
  std::string title = "Bode";
  std::string terminal = "pngcairo size 1000,1100 font 'Sans,10'";
  /// Coherence below this is drawn as a dashed line on the coherence panel.
  double coherence_min = 0.9;
};

/// A gnuplot script reading csv_path (as written by write_bode_csv for these responses) and
/// writing png_path: gain in dB, phase in degrees and coherence, each against f on a log axis.
std::string gnuplot_script(const std::filesystem::path& csv_path, const std::filesystem::path& png_path,
                           std::span<const NamedResponse> responses, const PlotOptions& options = {});
void write_gnuplot_script(const std::filesystem::path& script_path, const std::filesystem::path& csv_path,
                          const std::filesystem::path& png_path, std::span<const NamedResponse> responses,
                          const PlotOptions& options = {});

}  // namespace pneuma::analysis
