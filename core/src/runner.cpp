#include "pneuma/core/runner.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>

#include "pneuma/core/units.hpp"

namespace pneuma {

namespace {
std::atomic<int> g_stop{0};
extern "C" void on_stop_signal(int sig) { g_stop.store(sig); }

void progress_bar(double frac, double t_s, double total_s, double speed) {
  const int width = 30;
  const int fill = static_cast<int>(frac * width + 0.5);
  std::fprintf(stderr, "\r%3d%% [", static_cast<int>(frac * 100 + 0.5));
  for (int i = 0; i < width; ++i) std::fputc(i < fill ? '#' : ' ', stderr);
  std::fprintf(stderr, "] t = %.3f / %.3f s  %.0fx real time ", t_s, total_s, speed);
  std::fflush(stderr);
}
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool stop_requested() { return g_stop.load(std::memory_order_relaxed) != 0; }
void clear_stop_request() { g_stop.store(0); }

std::vector<SignalRef> log_columns(const Graph& g, Diagnostics& diags) {
  const auto& log = g.spec().log;
  std::vector<SignalRef> cols;
  std::string why;
  if (log.all || log.signals.empty()) {
    if (auto s = g.signals("all", why)) cols = *s;
    return cols;
  }
  for (const auto& [name, loc] : log.signals) {
    if (auto s = g.signals(name, why)) cols.insert(cols.end(), s->begin(), s->end());
    else diags.error(loc, "log: " + why);
  }
  return cols;
}

RunResult run_graph(Graph& g, const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  RunResult r;
  std::unique_ptr<Logger> logger;
  if (o.sink) {
    logger = std::make_unique<Logger>(o.columns, g.tick_ns(), o.log_period_ticks, *o.sink, FullPolicy::wait);
    logger->start();
  }
  const auto t0 = clock::now();
  bool drew = false;
  g.activate();
  const double total_s = static_cast<double>(o.ticks) * g.tick_s();
  for (std::int64_t n = 0; n < o.ticks; ++n) {
    try {
      g.tick();
    } catch (const std::exception& e) {
      const BlockInstance* b = g.block_of(g.current_block());
      r.reason = "block '" + (b ? b->name : std::string("?")) + "' threw: " + e.what();
      r.faulted = true;
    } catch (...) {
      const BlockInstance* b = g.block_of(g.current_block());
      r.reason = "block '" + (b ? b->name : std::string("?")) + "' threw a non-standard exception";
      r.faulted = true;
    }
    if (!r.faulted && g.fault().reason != nullptr) {
      const BlockInstance* b = g.block_of(g.fault().block);
      r.reason = "block '" + (b ? b->name : std::string("?")) + "' (" + (b ? b->type : std::string("?")) +
                 ") raised a fault: " + g.fault().reason;
      r.faulted = true;
    }
    if (logger) logger->sample(n);
    r.ticks = n + 1;
    if (r.faulted) {
      r.reason = "fault at t = " + format_seconds(n * g.tick_ns()) + " s: " + r.reason;
      g.enter_safe_state(r.reason.c_str());
      if (logger) logger->sample(n + 1);  // the safe state, one tick later
      break;
    }
    if (stop_requested()) {
      r.interrupted = true;
      r.reason = "stopped by signal at t = " + format_seconds(n * g.tick_ns()) + " s";
      g.enter_safe_state("stopped by signal");
      break;
    }
    if (o.progress && (n & 1023) == 1023) {
      const double wall = std::chrono::duration<double>(clock::now() - t0).count();
      if (wall > 1.0) {
        const double t = static_cast<double>(n + 1) * g.tick_s();
        progress_bar(t / total_s, t, total_s, t / wall);
        drew = true;
      }
    }
  }
  g.deactivate();
  if (logger) {
    logger->stop();
    r.rows = logger->written();
    r.dropped = logger->dropped();
  }
  r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  if (drew) {
    const double t = static_cast<double>(r.ticks) * g.tick_s();
    progress_bar(total_s > 0 ? t / total_s : 1.0, t, total_s, r.wall_s > 0 ? t / r.wall_s : 0.0);
    std::fputc('\n', stderr);
  }
  return r;
}

}  // namespace pneuma
