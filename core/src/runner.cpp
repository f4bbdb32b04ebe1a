#include "pneuma/core/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <unordered_map>

#include "pneuma/core/control_server.hpp"
#include "pneuma/core/files.hpp"
#include "pneuma/core/swap.hpp"
#include "pneuma/core/units.hpp"
#include "runner_detail.hpp"

namespace pneuma {

namespace {
std::atomic<int> g_stop{0};
extern "C" void on_stop_signal(int sig) { g_stop.store(sig); }
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : kStopSignals) sigaction(sig, &sa, nullptr);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, nullptr);  // a closed pipe or socket: EPIPE
  sigaction(SIGXFSZ, &ign, nullptr);  // a file size limit: EFBIG
}
bool stop_requested() { return g_stop.load(std::memory_order_relaxed) != 0; }
int stop_signal() { return g_stop.load(std::memory_order_relaxed); }
void clear_stop_request() { g_stop.store(0); }

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    default: return "signal " + std::to_string(sig);
  }
}

std::vector<SignalRef> log_columns(const Graph& g, Diagnostics& diags) {
  const auto& log = g.spec().log;
  std::vector<SignalRef> cols;
  std::string why;
  if (log.all || log.signals.empty()) {
    if (auto s = g.signals("all", why)) cols = *s;
    return cols;
  }
  std::unordered_map<std::string, int> first_line;  // a column twice would make a table no reader accepts
  for (const auto& [name, loc] : log.signals) {
    auto s = g.signals(name, why);
    if (!s) {
      diags.error(loc, "log: " + why);
      continue;
    }
    for (const auto& c : *s) {
      if (auto [it, fresh] = first_line.emplace(c.name, loc.line); !fresh)
        diags.error(loc, "log: signal '" + c.name + "' is listed twice (first at line " + std::to_string(it->second) +
                             "); each column appears once");
      else cols.push_back(c);
    }
  }
  return cols;
}

std::string events_csv(const Graph& g, const std::vector<Event>& events) {
  std::string out = "t,tick,event,block,detail\n";
  for (const auto& e : events) {
    std::string d = e.detail;
    for (auto& c : d)
      if (c == '"') c = '\'';
    out += format_seconds(e.tick * g.tick_ns()) + ',' + std::to_string(e.tick) + ',' + e.kind + ',' + e.block + ",\"" +
           d + "\"\n";
  }
  return out;
}

void write_events(const std::string& path, const Graph& g, const std::vector<Event>& events) {
  write_text_file(path, events_csv(g, events), "events file");
}

namespace detail {

void progress_bar(double frac, double t_s, double total_s, double speed) {
  const int width = 30;
  const int fill = static_cast<int>(frac * width + 0.5);
  std::fprintf(stderr, "\r%3d%% [", static_cast<int>(frac * 100 + 0.5));
  for (int i = 0; i < width; ++i) std::fputc(i < fill ? '#' : ' ', stderr);
  std::fprintf(stderr, "] t = %.3f / %.3f s  %.0fx real time ", t_s, total_s, speed);
  std::fflush(stderr);
}

bool TickRunner::run_one(std::int64_t n, std::int64_t* block_ns) {
  try {
    if (block_ns) g_.tick_timed(block_ns);
    else g_.tick();
  } catch (const std::exception& e) {
    const BlockInstance* b = g_.block_of(g_.current_block());
    fail(n, "exception", b ? b->name : "?", "block '" + (b ? b->name : std::string("?")) + "' threw: " + e.what());
  } catch (...) {
    const BlockInstance* b = g_.block_of(g_.current_block());
    fail(n, "exception", b ? b->name : "?",
         "block '" + (b ? b->name : std::string("?")) + "' threw a non-standard exception");
  }
  if (!r_.faulted && g_.fault().reason != nullptr) {
    const BlockInstance* b = g_.block_of(g_.fault().block);
    fail(n, "fault", b ? b->name : "?",
         "block '" + (b ? b->name : std::string("?")) + "' (" + (b ? b->type : std::string("?")) +
             ") raised a fault: " + g_.fault().reason);
  }
  if (!r_.faulted && nan_check_) {
    std::size_t elem = 0;
    if (const PortInfo* p = g_.first_nonfinite(&elem)) {
      const BlockInstance* b = g_.owner_of(p);
      std::string port = (b ? b->name : std::string("?")) + "." + p->name;
      if (p->type.size > 1) port += "[" + std::to_string(elem) + "]";
      fail(n, "fault", b ? b->name : "?", "NaN or infinity on " + port);
    }
  }
  if (logger_) logger_->sample(n);
  r_.ticks = n + 1;
  if (r_.faulted) {
    g_.enter_safe_state(r_.reason.c_str());
    if (logger_) logger_->sample(n + 1);  // the safe state, one tick later
    return false;
  }
  if (stop_requested()) {
    const int sig = stop_signal();
    r_.interrupted = true;
    r_.reason = "stopped by " + signal_name(sig) + " at t = " + format_seconds(n * g_.tick_ns()) + " s";
    r_.events.push_back({n, "stop", "", r_.reason});
    g_.enter_safe_state(sig == SIGHUP    ? "stopped by SIGHUP"
                        : sig == SIGQUIT ? "stopped by SIGQUIT"
                        : sig == SIGINT  ? "stopped by SIGINT"
                                         : "stopped by SIGTERM");
    return false;
  }
  return true;
}

void TickRunner::fail(std::int64_t n, const char* kind, const std::string& block, const std::string& why) {
  if (r_.faulted) return;
  r_.faulted = true;
  r_.reason = "fault at t = " + format_seconds(n * g_.tick_ns()) + " s: " + why;
  r_.events.push_back({n, kind, block, why});
}

}  // namespace detail

RunResult run_graph(Graph& g, const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  RunResult r;
  std::unique_ptr<Logger> logger;
  if (o.sink) {
    logger = std::make_unique<Logger>(o.columns, g.tick_ns(), o.log_period_ticks, *o.sink,
                                      o.pacing == Pacing::none ? FullPolicy::wait : FullPolicy::drop,
                                      o.pacing == Pacing::none ? 8192 : 1 << 16);
    logger->on_error = o.on_log_error;
    logger->start();
  }
  const auto t0 = clock::now();
  g.activate();
  if (o.control) o.control->start();
  detail::TickRunner tr(g, r, logger.get(), g.spec().nan_is_fault);
  if (o.pacing != Pacing::none) {
    detail::run_paced(g, o, tr, r);
  } else {
    bool drew = false;
    const double total_s = static_cast<double>(o.ticks) * g.tick_s();
    for (std::int64_t n = 0; n < o.ticks; ++n) {
      if (o.control) {
        o.control->on_tick_boundary();
        o.control->ticks.store(n, std::memory_order_relaxed);
      }
      if (!tr.run_one(n)) break;
      if (o.progress && (n & 1023) == 1023) {
        const double wall = std::chrono::duration<double>(clock::now() - t0).count();
        if (wall > 1.0) {
          const double t = static_cast<double>(n + 1) * g.tick_s();
          detail::progress_bar(t / total_s, t, total_s, t / wall);
          drew = true;
        }
      }
    }
    if (drew) {
      const double wall = std::chrono::duration<double>(clock::now() - t0).count();
      const double t = static_cast<double>(r.ticks) * g.tick_s();
      detail::progress_bar(total_s > 0 ? t / total_s : 1.0, t, total_s, wall > 0 ? t / wall : 0.0);
      std::fputc('\n', stderr);
    }
  }
  if (o.control) {
    o.control->stop();
    for (auto& e : o.control->events()) r.events.push_back(std::move(e));
  }
  g.deactivate();
  for (const auto& [tick, plan] : g.applied_swaps()) {
    const bool refused = plan->refused.load();
    r.events.push_back({tick, refused ? "swap-refused" : "swap", g.blocks()[plan->block_index].name,
                        (refused ? "refused while a safety trip was active: " : "") + std::string("from ") +
                            (refused ? plan->to.empty() ? "?" : g.blocks()[plan->block_index].type : plan->from) +
                            " to " + plan->to});
  }
  if (logger) {
    logger->stop();
    r.rows = logger->written();
    r.dropped = logger->dropped();
    r.log_error = logger->error();
    r.log_lost = logger->lost();
    if (!r.log_error.empty())
      r.events.push_back({std::max<std::int64_t>(0, logger->error_tick()), "log-error", "",
                          r.log_error + "; " + std::to_string(r.log_lost) + " rows from this tick on are lost"});
  }
  std::stable_sort(r.events.begin(), r.events.end(), [](const Event& a, const Event& b) { return a.tick < b.tick; });
  r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  return r;
}

}  // namespace pneuma
