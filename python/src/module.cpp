// The `pneuma` Python module's C++ part (pneuma._pneuma): graphs loaded and run by core,
// exactly as `pneuma run` does, their logs handed to numpy; sweeps (tools/sweep) and
// identification (identification/) called in process. The pure-Python part is
// python/pneuma/__init__.py. Every call that runs a graph releases the GIL.
#include "convert.hpp"
#include "pneuma/base/csv_table.hpp"
#include "pneuma/base/diagnostics.hpp"
#include "pneuma/base/version.hpp"

namespace pneuma::py_bind {

void bind_errors(py::module_& m) {
  static py::exception<GraphError> graph_error(m, "GraphError", PyExc_ValueError);
  // a bad data file (a log, a CSV): "FILE:LINE:COL: error: ..." or "FILE: error: byte N: ..."
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  // .file .line .column .message: the first diagnostic; .diagnostics: all of them (tuples)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const GraphError& e) {
      py::gil_scoped_acquire gil;
      py::list all;
      for (const auto& d : e.diagnostics().list())
        all.append(py::make_tuple(d.loc.file.str(), d.loc.line, d.loc.col, d.message));
      py::object err = py::reinterpret_borrow<py::object>(graph_error.ptr())(py::str(e.what()));
      const auto& list = e.diagnostics().list();
      const Diagnostic first = list.empty() ? Diagnostic{} : list.front();
      err.attr("file") = first.loc.file.str();
      err.attr("line") = first.loc.line;
      err.attr("column") = first.loc.col;
      err.attr("message") = list.empty() ? std::string(e.what()) : first.message;
      err.attr("diagnostics") = all;
      PyErr_SetObject(graph_error.ptr(), err.ptr());
    }
  });
}

}  // namespace pneuma::py_bind

PYBIND11_MODULE(_pneuma, m) {
  m.doc() = "pneuma's graphs, sweeps and identification in process (see docs/python.md)";
  // numpy's C API is looked up once, here, while the import holds the GIL: left to the
  // first array made, two threads' first runs at once deadlock (pybind11's lookup is a
  // function-local static whose initialisation imports numpy, which lets the GIL go, and
  // the other thread then waits on the static's guard while holding the GIL)
  (void)pybind11::array_t<double>(0);
  (void)pybind11::array_t<std::int64_t>(0);
  m.attr("__version__") = pneuma::kVersion;
  pneuma::py_bind::bind_errors(m);
  pneuma::py_bind::bind_graph(m);
  pneuma::py_bind::bind_sweep(m);
  pneuma::py_bind::bind_freqresp(m);
#ifdef PNEUMA_HAVE_IDENTIFY
  pneuma::py_bind::bind_identify(m);
#endif
}
