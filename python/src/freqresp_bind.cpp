// pneuma.freqresp(): the measurement of `pneuma freqresp` (analysis/freqresp_graph.hpp) in
// process, its curves as numpy arrays and its summary as the command's JSON.
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "interruptible.hpp"
#include "pneuma/analysis/freqresp/phase.hpp"
#include "pneuma/analysis/freqresp_graph.hpp"
#include "pneuma/base/units.hpp"

namespace pneuma::py_bind {

void bind_freqresp(py::module_& m) {
  m.def(
      "_freqresp",
      [](const std::string& graph, const std::string& inject, double amplitude, double f_min_hz, double f_max_hz,
         const std::vector<std::string>& measure, const std::string& excitation, std::size_t lines, std::size_t periods,
         const std::string& start, double coherence, const std::vector<std::string>& sets,
         const std::vector<std::string>& plugin_paths) {
        analysis::FreqRespOptions o;
        o.graph = graph;
        o.inject = inject;
        o.amplitude = amplitude;
        o.f_min_hz = f_min_hz;
        o.f_max_hz = f_max_hz;
        o.measure = measure;
        o.excitation = excitation;
        o.lines = lines;
        o.periods = periods;
        std::string why;
        const auto ns = parse_duration_ns(start, why);
        if (!ns) throw py::value_error("start '" + start + "': " + why);
        o.start_s = static_cast<double>(*ns) / 1e9;
        o.coherence_min = coherence;
        o.sets = sets;
        o.plugin_paths = with_defaults(plugin_paths);
        auto r = run_interruptible([&](const std::atomic<int>*) { return analysis::measure_freqresp(o); });
        py::dict curves;
        for (auto& c : r.curves) {
          py::dict d;
          std::vector<double> gain, phase;
          for (std::size_t i = 0; i < c.response.size(); ++i) gain.push_back(c.response.gain(i));
          phase = analysis::unwrap_phase_deg(c.response, {.coherence_min = o.coherence_min});
          d["f_hz"] = owning_array(std::vector<double>(c.response.f_hz));
          d["h"] = py::array(py::cast(c.response.h));
          d["gain"] = owning_array(std::move(gain));
          d["phase_deg"] = owning_array(std::move(phase));
          d["coherence"] = owning_array(std::vector<double>(c.response.coherence));
          curves[py::str(c.name)] = d;
        }
        return py::make_tuple(curves, analysis::freqresp_summary_json(o, r));
      },
      py::arg("graph"), py::arg("inject"), py::arg("amplitude"), py::arg("f_min_hz"), py::arg("f_max_hz"),
      py::arg("measure"), py::arg("excitation"), py::arg("lines"), py::arg("periods"), py::arg("start"),
      py::arg("coherence"), py::arg("sets"), py::arg("plugin_paths"));
}

}  // namespace pneuma::py_bind
