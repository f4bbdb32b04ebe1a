// `pneuma freqresp`: the frequency response of a graph between an injection at an input
// and measured signals (pneuma/analysis/freqresp_graph.hpp): OUT/freqresp.csv (gain, phase,
// coherence per frequency and curve), OUT/freqresp.json (crossover, margins, bandwidth,
// the excitation and its amplitude), OUT/freqresp.gp and .png (gnuplot Bode figure). Exit 0
// when measured, 1 when the graph or the run failed, 2 usage.
#include <filesystem>
#include <iostream>

#include <boost/program_options.hpp>

#include "commands.hpp"
#include "pneuma/analysis/freqresp/report.hpp"
#include "pneuma/analysis/freqresp_graph.hpp"
#include "pneuma/analysis/gnuplot.hpp"
#include "pneuma/base/diagnostics.hpp"
#include "pneuma/base/files.hpp"
#include "pneuma/base/text.hpp"
#include "pneuma/base/units.hpp"

namespace po = boost::program_options;

namespace pneuma::cli {

namespace {

double quantity(const std::string& text, const char* unit, const std::string& what) {
  std::string why;
  const auto v = convert_to(text, unit, why);
  if (!v) throw po::error(what + " '" + text + "': " + why);
  return *v;
}

std::string fmt(double v) { return format_number(v, 4); }

}  // namespace

int cmd_freqresp(const Args& args) {
  const char* usage =
      "usage: pneuma freqresp GRAPH --inject BLOCK.INPUT --amplitude A --band F1:F2 [--measure SIGNAL]... --out DIR\n"
      "       [--excitation multisine|log_chirp|stepped_sine] [--lines N] [--periods P] [--start T] [--set K=V]...\n"
      "  The input BLOCK.INPUT reads its signal (or constant) + d; d is the excitation, of peak A in the\n"
      "  input's unit, over the band F1:F2 (e.g. 0.5Hz:40Hz). Where the input read a signal, the loop is\n"
      "  broken there: L, S, T, the crossover and the margins; every measured signal gives SIGNAL/d.";
  po::options_description o("options");
  o.add_options()("graph", po::value<std::string>(), "graph file (YAML)")(
      "inject,i", po::value<std::string>(), "BLOCK.INPUT where d is added")(
      "measure,m", po::value<std::vector<std::string>>()->composing(), "a signal whose response to d is wanted (repeatable)")(
      "amplitude,a", po::value<std::string>(), "peak of d, in the injected input's unit")(
      "band,b", po::value<std::string>(), "F1:F2, e.g. 0.5Hz:40Hz (0 < F1 < F2 < Nyquist)")(
      "excitation,e", po::value<std::string>()->default_value("multisine"), "multisine, log_chirp or stepped_sine")(
      "lines", po::value<std::size_t>()->default_value(30), "multisine lines or stepped-sine steps, log-spaced")(
      "periods", po::value<std::size_t>()->default_value(8), "multisine periods (or chirp sweeps) averaged")(
      "start", po::value<std::string>()->default_value("2s"), "simulated time before d starts (the loop settles)")(
      "coherence", po::value<double>()->default_value(0.9), "points with less are not used for margins")(
      "set", po::value<std::vector<std::string>>()->composing(), "override, as in pneuma run (repeatable)")(
      "plugin-path", po::value<std::vector<std::string>>()->composing(), "extra folder to look for plugins in")(
      "out,o", po::value<std::string>(), "output folder (freqresp.csv, freqresp.json, freqresp.png)")(
      "no-figure", "do not draw the figure")("help,h", "show this help");
  po::positional_options_description pos;
  pos.add("graph", 1);
  po::variables_map vm;
  analysis::FreqRespOptions opt;
  try {
    po::store(po::command_line_parser(args).options(o).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
      std::cout << usage << "\n" << o;
      return 0;
    }
    for (const char* k : {"graph", "inject", "amplitude", "band", "out"})
      if (!vm.count(k)) throw po::error(std::string("missing ") + (std::string(k) == "graph" ? "GRAPH" : "--" + std::string(k)));
    opt.graph = vm["graph"].as<std::string>();
    opt.inject = vm["inject"].as<std::string>();
    if (vm.count("measure"))
      for (const auto& m : vm["measure"].as<std::vector<std::string>>())
        for (std::size_t at = 0; at <= m.size();) {  // comma-separated too
          const auto comma = std::min(m.find(',', at), m.size());
          if (const auto s = trim_blanks(std::string_view(m).substr(at, comma - at)); !s.empty()) opt.measure.emplace_back(s);
          at = comma + 1;
        }
    opt.amplitude = quantity(vm["amplitude"].as<std::string>(), "", "--amplitude");
    const std::string band = vm["band"].as<std::string>();
    const auto colon = band.find(':');
    if (colon == std::string::npos) throw po::error("--band '" + band + "': expected F1:F2, e.g. 0.5Hz:40Hz");
    opt.f_min_hz = quantity(band.substr(0, colon), "Hz", "--band");
    opt.f_max_hz = quantity(band.substr(colon + 1), "Hz", "--band");
    opt.excitation = vm["excitation"].as<std::string>();
    opt.lines = vm["lines"].as<std::size_t>();
    opt.periods = vm["periods"].as<std::size_t>();
    opt.start_s = quantity(vm["start"].as<std::string>(), "s", "--start");
    opt.coherence_min = vm["coherence"].as<double>();
    if (vm.count("set")) opt.sets = vm["set"].as<std::vector<std::string>>();
    if (vm.count("plugin-path")) opt.plugin_paths = vm["plugin-path"].as<std::vector<std::string>>();
  } catch (const std::exception& e) {
    std::cerr << "pneuma freqresp: " << e.what() << "\n" << usage << "\n";
    return 2;
  }
  const std::string out = vm["out"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "pneuma freqresp: error: cannot create '" << out << "': " << ec.message() << "\n";
    return 1;
  }
  std::vector<FileRole> outputs;
  for (const char* f : {"freqresp.csv", "freqresp.json", "freqresp.gp", "freqresp.png"})
    outputs.push_back({"the frequency response output", out + "/" + f});
  if (const auto errors = check_output_paths(outputs, {{"the graph file", opt.graph}}); !errors.empty()) {
    for (const auto& e : errors) std::cerr << "pneuma freqresp: error: " << e << "\n";
    return 1;
  }
  analysis::FreqRespResult r;
  try {
    r = analysis::measure_freqresp(opt);
  } catch (const GraphError& e) {
    std::cerr << e.diagnostics().str();
    return 1;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pneuma freqresp: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pneuma freqresp: error: " << e.what() << "\n";
    return 1;
  }
  std::vector<analysis::NamedResponse> named;
  for (const auto& c : r.curves) named.push_back({c.name, &c.response});
  try {
    write_text_file(out + "/freqresp.csv", analysis::bode_csv(named, {.coherence_min = opt.coherence_min}), "freqresp output");
    write_text_file(out + "/freqresp.json", analysis::freqresp_summary_json(opt, r), "freqresp output");
    if (!vm.count("no-figure")) {
      write_text_file(out + "/freqresp.gp",
                      analysis::gnuplot_script("freqresp.csv", "freqresp.png", named,
                                               {.title = opt.graph + ": " + r.injected, .coherence_min = opt.coherence_min}),
                      "freqresp output");
    }
  } catch (const std::exception& e) {
    std::cerr << "pneuma freqresp: error: " << e.what() << "\n";
    return 1;
  }
  std::cout << opt.graph << ": " << r.injected << ", " << r.excitation.kind << " of peak " << fmt(opt.amplitude) << " over "
            << fmt(r.excitation.f_min_hz) << "-" << fmt(r.excitation.f_max_hz) << " Hz, " << fmt(r.duration_s) << " s simulated\n";
  if (r.margins) {
    const auto& m = *r.margins;
    if (m.phase_margin)
      std::cout << "  loop gain L: crossover " << fmt(m.phase_margin->omega_rad_s) << " rad/s (" << fmt(m.phase_margin->f_hz)
                << " Hz), phase margin " << fmt(m.phase_margin->phase_margin_deg) << " deg\n";
    else
      std::cout << "  loop gain L: " << m.phase_margin_note << "\n";
    if (m.gain_margin)
      std::cout << "  gain margin " << fmt(m.gain_margin->gain_margin_db) << " dB at " << fmt(m.gain_margin->omega_rad_s)
                << " rad/s\n";
    else
      std::cout << "  gain margin: " << m.gain_margin_note << "\n";
  }
  for (const auto& c : r.curves)
    if (c.bandwidth) {
      std::cout << "  " << c.name << ": ";
      if (c.bandwidth->f_hz)
        std::cout << "-3 dB bandwidth " << fmt(*c.bandwidth->omega_rad_s()) << " rad/s ("
                  << fmt(*c.bandwidth->f_hz) << " Hz)";
      else
        std::cout << c.bandwidth->note;
      std::cout << ", low-frequency gain " << fmt(c.bandwidth->reference_gain) << "\n";
    }
  if (!vm.count("no-figure")) {
    std::string why;
    if (!analysis::have_gnuplot()) {
      std::cerr << "pneuma freqresp: gnuplot not found: the figure is not drawn (" << out << "/freqresp.gp)\n";
      return 1;
    }
    if (!analysis::run_gnuplot(out, "freqresp.gp", why)) {
      std::cerr << "pneuma freqresp: error: " << why << "\n";
      return 1;
    }
  }
  std::cerr << "pneuma freqresp: wrote " << out << "/freqresp.csv, " << out << "/freqresp.json"
            << (vm.count("no-figure") ? "" : ", " + out + "/freqresp.png") << "\n";
  return r.faulted ? 1 : 0;
}

}  // namespace pneuma::cli
