// pneuma reproduce (the command's front-end is tools/cli/cmd_reproduce.cpp)
// Runs every case of configs/paper/ (one Graph per case, cases spread over the cores),
// then writes DIR/metrics.csv, DIR/REPORT.md, DIR/data/*.dat and, with gnuplot, one PNG
// and one SVG per figure. Exit: 0 ok; 1 a case failed to load or run, or figures were
// asked for and gnuplot is missing or failed (metrics.csv and REPORT.md are still written);
// 2 usage (the front-end's).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "cases.hpp"
#include "plots.hpp"
#include "pneuma/core/progress.hpp"
#include "report.hpp"
#include "reproduce.hpp"

namespace fs = std::filesystem;

namespace pneuma::reproduce {

namespace {

std::string default_configs() {
  if (fs::is_directory("configs/paper")) return "configs/paper";
  return std::string(PNEUMA_SOURCE_DIR) + "/configs/paper";
}

// Runs `n` jobs over `threads` threads; `job(i)` must be thread-safe.
template <class F>
void parallel_for(std::size_t n, unsigned threads, bool bar, const char* what, F job) {
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex out;
  ProgressBar progress(what, bar);
  auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      job(i);
      const std::size_t d = ++done;
      if (bar) {
        std::lock_guard<std::mutex> l(out);
        progress.update(static_cast<double>(d) / static_cast<double>(n), std::to_string(d) + "/" + std::to_string(n));
        if (d == n) progress.finish();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace

int run(const Options& opt) {
  const std::string out = opt.out;
  const std::string configs = !opt.configs.empty() ? opt.configs : default_configs();
  const auto ids = reproduce::discover_cases(configs, opt.only);
  if (ids.empty()) {
    std::cerr << "pneuma reproduce: no case in '" << configs << "' matches '" << opt.only << "'\n";
    return 1;
  }
  if (opt.list) {
    for (const auto& id : ids) std::cout << id.name << "\n";
    return 0;
  }
  std::error_code ec;
  for (const char* sub : {"", "/data", "/plots"}) fs::create_directories(out + sub, ec);
  if (ec) {
    std::cerr << "pneuma reproduce: cannot create '" << out << "': " << ec.message() << "\n";
    return 1;
  }
  unsigned jobs = opt.jobs;
  if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
  const bool bar = isatty(STDERR_FILENO) != 0;
  const auto t0 = std::chrono::steady_clock::now();

  std::vector<reproduce::CaseRun> runs(ids.size());
  parallel_for(ids.size(), jobs, bar, "cases", [&](std::size_t i) {
    runs[i] = reproduce::run_case(ids[i]);
    if (runs[i].error.empty()) reproduce::write_case_data(out, runs[i]);
  });
  int rc = 0;
  for (const auto& r : runs)
    if (!r.error.empty()) {
      std::cerr << "pneuma reproduce: " << r.id.name << ": " << r.error << "\n";
      rc = 1;
    }

  std::map<std::string, reproduce::FigureSpec> figs;
  for (const auto& r : runs) {
    if (!r.error.empty()) continue;
    auto& f = figs[r.id.group()];
    f.group = r.id.group();
    f.title = reproduce::figure_title(r.id.figure, r.id.plant, r.sig.force_ref);
    f.runs.push_back(&r);
  }
  std::vector<std::string> scripts;
  for (const auto& [g, f] : figs) scripts.push_back(reproduce::write_figure_script(out, f));
  bool plotted = false;
  std::string plot_note;
  if (!opt.plots) {
    plot_note = "figures not drawn (--no-plots); scripts in plots/";
  } else if (!reproduce::have_gnuplot()) {
    plot_note = "gnuplot not found: figures not drawn (install it: apt-get install -y --no-install-recommends gnuplot-nox; "
                "then run the scripts in plots/ or this command again)";
    std::cerr << "pneuma reproduce: " << plot_note << "\n";
    rc = 1;
  } else {
    std::mutex m;
    parallel_for(scripts.size(), jobs, bar, "figures", [&](std::size_t i) {
      std::string why;
      if (!reproduce::run_gnuplot(out, scripts[i], why)) {
        std::lock_guard<std::mutex> l(m);
        std::cerr << "pneuma reproduce: " << why << "\n";
        rc = 1;
      }
    });
    plotted = true;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reproduce::ReportInfo info{configs, opt.only, jobs, wall, plotted, plot_note};
  reproduce::write_metrics_csv(out + "/metrics.csv", runs);
  reproduce::write_report(out + "/REPORT.md", runs, figs, info);
  std::fprintf(stderr, "%zu cases, %zu figures in %.1f s on %u threads: %s/REPORT.md, %s/metrics.csv\n", runs.size(),
               figs.size(), wall, jobs, out.c_str(), out.c_str());
  return rc;
}

}  // namespace pneuma::reproduce
