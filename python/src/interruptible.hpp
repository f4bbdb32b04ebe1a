// Ctrl-C during a long call into C++: the work runs on a thread of its own, without the
// GIL, while the calling thread looks at Python's pending signals every 50 ms. A signal
// whose Python handler raises (SIGINT: KeyboardInterrupt) asks the work to stop through the
// run's stop flag (RunOptions::stop: safe state, stop event); the call then raises that
// exception once the work has stopped. Only Python's main thread receives signals; in
// another thread this is a plain call without the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace pneuma::py_bind {

namespace py = pybind11;

template <class Work>
auto run_interruptible(Work&& work) -> decltype(work(static_cast<const std::atomic<int>*>(nullptr))) {
  using R = decltype(work(static_cast<const std::atomic<int>*>(nullptr)));
  std::atomic<int> stop{0};
  std::optional<R> out;
  std::exception_ptr failed;
  bool interrupted = false;
  {
    py::gil_scoped_release nogil;
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread worker([&] {
      try {
        out.emplace(work(&stop));
      } catch (...) {
        failed = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {  // the handler raised: its exception is now set
          interrupted = true;
          stop.store(SIGINT);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failed) std::rethrow_exception(failed);
  return std::move(*out);
}

}  // namespace pneuma::py_bind
