#include "pneuma/analysis/freqresp/report.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "pneuma/analysis/freqresp/phase.hpp"

namespace pneuma::analysis {

namespace {

using nlohmann::json;

std::string column(const std::string& prefix, const char* quantity) {
  return prefix.empty() ? std::string(quantity) : prefix + "_" + quantity;
}

void check_grid(std::span<const NamedResponse> responses) {
  if (responses.empty()) throw std::invalid_argument("report: no response given");
  const FrequencyResponse& first = *responses.front().response;
  first.validate();
  for (const NamedResponse& r : responses) {
    r.response->validate();
    if (r.response->f_hz != first.f_hz) {
      throw std::invalid_argument("report: response '" + r.name + "' is on a different frequency grid from '" +
                                  responses.front().name + "'; evaluate it on the same frequencies");
    }
  }
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("report: cannot open " + path.string() + " for writing");
  out << text;
  if (!out) throw std::runtime_error("report: writing " + path.string() + " failed");
}

json optional_number(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json gain_crossover_json(const GainCrossover& c) {
  return {{"f_hz", c.f_hz}, {"omega_rad_s", c.omega_rad_s}, {"phase_deg", c.phase_deg},
          {"phase_margin_deg", c.phase_margin_deg}};
}

json phase_crossover_json(const PhaseCrossover& c) {
  return {{"f_hz", c.f_hz}, {"omega_rad_s", c.omega_rad_s}, {"phase_deg", c.phase_deg},
          {"gain", c.gain}, {"gain_margin_db", c.gain_margin_db}};
}

json margins_json(const Margins& m) {
  json j;
  j["band_used_hz"] = {m.band_min_hz, m.band_max_hz};
  j["points_used"] = m.points_used;
  if (m.phase_margin) {
    j["crossover_hz"] = m.phase_margin->f_hz;
    j["crossover_rad_s"] = m.phase_margin->omega_rad_s;
    j["phase_margin_deg"] = m.phase_margin->phase_margin_deg;
  } else {
    j["crossover_hz"] = nullptr;
    j["crossover_rad_s"] = nullptr;
    j["phase_margin_deg"] = nullptr;
    j["phase_margin_note"] = m.phase_margin_note;
  }
  if (m.gain_margin) {
    j["phase_crossover_hz"] = m.gain_margin->f_hz;
    j["phase_crossover_rad_s"] = m.gain_margin->omega_rad_s;
    j["gain_margin_db"] = m.gain_margin->gain_margin_db;
  } else {
    j["phase_crossover_hz"] = nullptr;
    j["phase_crossover_rad_s"] = nullptr;
    j["gain_margin_db"] = nullptr;
    j["gain_margin_note"] = m.gain_margin_note;
  }
  j["gain_crossovers"] = json::array();
  for (const auto& c : m.gain_crossovers) j["gain_crossovers"].push_back(gain_crossover_json(c));
  j["phase_crossovers"] = json::array();
  for (const auto& c : m.phase_crossovers) j["phase_crossovers"].push_back(phase_crossover_json(c));
  return j;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string bode_csv(std::span<const NamedResponse> responses, const CsvOptions& options) {
  check_grid(responses);
  const std::vector<double>& f = responses.front().response->f_hz;
  std::vector<std::vector<double>> phases;
  for (const NamedResponse& r : responses) {
    phases.push_back(unwrap_phase_deg(*r.response, {options.coherence_min, options.first_phase_max_deg}));
  }
  std::ostringstream os;
  os.precision(10);
  os << "f_hz,omega_rad_s";
  for (const NamedResponse& r : responses) {
    os << ',' << column(r.name, "gain") << ',' << column(r.name, "gain_db") << ',' << column(r.name, "phase_deg") << ','
       << column(r.name, "coherence");
  }
  os << '\n';
  for (std::size_t i = 0; i < f.size(); ++i) {
    os << f[i] << ',' << omega_rad_s(f[i]);
    for (std::size_t j = 0; j < responses.size(); ++j) {
      const FrequencyResponse& r = *responses[j].response;
      os << ',' << r.gain(i) << ',' << r.gain_db(i) << ',' << phases[j][i] << ',';
      if (r.coherence.empty()) {
        os << "nan";
      } else {
        os << r.coherence[i];
      }
    }
    os << '\n';
  }
  return os.str();
}

void write_bode_csv(const std::filesystem::path& path, std::span<const NamedResponse> responses,
                    const CsvOptions& options) {
  write_text(path, bode_csv(responses, options));
}

std::string summary_json(const Summary& s) {
  json j;
  j["title"] = s.title;
  const ExcitationSummary& e = s.excitation;
  j["excitation"] = {{"kind", e.kind},
                     {"f_min_hz", e.f_min_hz},
                     {"f_max_hz", e.f_max_hz},
                     {"amplitude", e.amplitude},
                     {"amplitude_definition", e.amplitude_definition},
                     {"lines", e.lines},
                     {"duration_s", e.duration_s},
                     {"sample_period_s", e.sample_period_s},
                     {"details", e.details}};
  j["band_hz"] = {e.f_min_hz, e.f_max_hz};
  j["amplitude"] = e.amplitude;
  j["coherence_min"] = s.coherence_min;
  if (s.margins) {
    j["loop_gain"] = margins_json(*s.margins);
  } else {
    j["loop_gain"] = nullptr;
  }
  if (s.bandwidth || s.peak) {
    json c;
    if (s.bandwidth) {
      c["bandwidth_hz"] = optional_number(s.bandwidth->f_hz);
      c["bandwidth_rad_s"] = optional_number(s.bandwidth->omega_rad_s());
      c["reference_gain"] = s.bandwidth->reference_gain;
      c["reference_f_hz"] = s.bandwidth->reference_f_hz;
      if (!s.bandwidth->f_hz) c["bandwidth_note"] = s.bandwidth->note;
    }
    if (s.peak) {
      c["peak_hz"] = optional_number(s.peak->f_hz);
      c["peak_gain"] = s.peak->gain;
      c["peak_gain_db"] = s.peak->gain_db;
      c["peak_relative_db"] = s.peak->relative_db;
      if (!s.peak->f_hz) c["peak_note"] = s.peak->note;
    }
    j["closed_loop"] = c;
  } else {
    j["closed_loop"] = nullptr;
  }
  return j.dump(2) + "\n";
}

void write_summary_json(const std::filesystem::path& path, const Summary& summary) {
  write_text(path, summary_json(summary));
}

std::string gnuplot_script(const std::filesystem::path& csv_path, const std::filesystem::path& png_path,
                           std::span<const NamedResponse> responses, const PlotOptions& options) {
  check_grid(responses);
  const std::string data = quoted(csv_path.string());
  // Column of quantity q (0 gain, 1 gain_db, 2 phase_deg, 3 coherence) of response r in the CSV.
  const auto col = [](std::size_t r, int q) { return 3 + 4 * r + static_cast<std::size_t>(q); };
  const auto panel = [&](int q, bool skip_models) {
    std::string plot = "plot ";
    bool first = true;
    for (std::size_t r = 0; r < responses.size(); ++r) {
      const bool model = responses[r].response->coherence.empty();
      if (model && skip_models) continue;
      if (!first) plot += ", \\\n     ";
      first = false;
      const std::string title = responses[r].name.empty() ? "H" : responses[r].name;
      // The colour follows the response, so it stays the same on the coherence panel, where models are left out.
      plot += data + " skip 1 using 1:" + std::to_string(col(r, q)) +
              (model ? " with lines lw 2 dt 2" : " with linespoints pt 7 ps 0.5 lw 1.5") + " lc " +
              std::to_string(r + 1) + " title " + quoted(title) + " noenhanced";
    }
    return plot;
  };
  std::ostringstream os;
  os << "# Bode figure: gain, unwrapped phase and coherence against frequency (log axis).\n"
     << "set terminal " << options.terminal << "\n"
     << "set output " << quoted(png_path.string()) << "\n"
     << "set datafile separator ','\n"
     << "set logscale x\n"
     << "set autoscale xfix\n"
     << "set format x '%g'\n"
     << "set grid xtics mxtics ytics\n"
     << "set key top right\n"
     << "set lmargin 12\n"
     << "set multiplot layout 3,1 title " << quoted(options.title) << " noenhanced\n"  // file names have '_'
     << "set ylabel 'gain [dB]'\n"
     << panel(1, false) << "\n"
     << "set ylabel 'phase [deg]'\n"
     << panel(2, false) << "\n"
     << "set ylabel 'coherence γ²'\n"
     << "set xlabel 'frequency [Hz]'\n"
     << "set yrange [0:1.05]\n"
     << "set key bottom left\n";
  std::string coherence_plot = panel(3, true);
  if (coherence_plot == "plot ") {
    os << "plot " << options.coherence_min << " with lines dt 2 lc 'gray' title 'threshold'\n";
  } else {
    os << coherence_plot << ", \\\n     " << options.coherence_min << " with lines dt 2 lc 'gray' title 'threshold'\n";
  }
  os << "unset multiplot\n";
  return os.str();
}

void write_gnuplot_script(const std::filesystem::path& script_path, const std::filesystem::path& csv_path,
                          const std::filesystem::path& png_path, std::span<const NamedResponse> responses,
                          const PlotOptions& options) {
  write_text(script_path, gnuplot_script(csv_path, png_path, responses, options));
}

}  // namespace pneuma::analysis
