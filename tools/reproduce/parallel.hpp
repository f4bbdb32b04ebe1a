// Jobs spread over threads with a progress bar on a terminal (pneuma reproduce).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace pneuma::reproduce {

/// Runs job(0) … job(n − 1) over `threads` threads; `job` must be thread-safe.
template <class F>
void parallel_for(std::size_t n, unsigned threads, bool bar, const char* what, F job) {
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex out;
  auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      job(i);
      const std::size_t d = ++done;
      if (bar) {
        std::lock_guard<std::mutex> l(out);
        const int w = 40, k = static_cast<int>(w * d / n);
        std::fprintf(stderr, "\r%-8s [%s%s] %zu/%zu", what, std::string(k, '#').c_str(), std::string(w - k, ' ').c_str(),
                     d, n);
        if (d == n) std::fprintf(stderr, "\n");
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace pneuma::reproduce
