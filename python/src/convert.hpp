// Between the C++ library and Python: buffers handed to numpy without a copy, graph
// errors raised as pneuma.GraphError with file, line, column and message.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace pneuma::py_bind {

namespace py = pybind11;

/// A 1-D array that owns `v`'s buffer (moved into a capsule; no element is copied).
template <class T>
py::array owning_array(std::vector<T>&& v) {
  auto* held = new std::vector<T>(std::move(v));
  py::capsule owner(held, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(held->size())}, {static_cast<py::ssize_t>(sizeof(T))}, held->data(),
                        owner);
}

/// `paths`, then the module's own plugin folders (set from __init__.py).
std::vector<std::string> with_defaults(std::vector<std::string> paths);

void bind_errors(py::module_& m);
void bind_graph(py::module_& m);
void bind_sweep(py::module_& m);
void bind_freqresp(py::module_& m);
void bind_identify(py::module_& m);

}  // namespace pneuma::py_bind
