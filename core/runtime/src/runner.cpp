#include "pneuma/runtime/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <unordered_map>

#include "pneuma/base/files.hpp"
#include "pneuma/runtime/swap.hpp"
#include "pneuma/base/units.hpp"
#include "runner_detail.hpp"

namespace pneuma {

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

namespace detail {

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
  if (tap_) tap_->sample(n);
  r_.ticks = n + 1;
  for (const auto& applied = g_.applied_swaps(); swaps_seen_ < applied.size(); ++swaps_seen_)
    events_.post_swap(applied[swaps_seen_].first, applied[swaps_seen_].second);
  if (r_.faulted) {
    g_.enter_safe_state(r_.reason.c_str());
    if (logger_) logger_->sample(n + 1);  // the safe state, one tick later
    return false;
  }
  const int asked = stop_ != nullptr ? stop_->load(std::memory_order_relaxed) : 0;
  if (stop_requested() || asked != 0) {
    const int sig = stop_requested() ? stop_signal() : asked;
    r_.interrupted = true;
    r_.reason = "stopped by " + signal_name(sig) + " at t = " + format_seconds(n * g_.tick_ns()) + " s";
    r_.events.push_back({n, "stop", "", r_.reason});
    g_.enter_safe_state(stop_reason(sig));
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
  EventLog memory_only;
  EventLog& events = o.events ? *o.events : memory_only;
  std::unique_ptr<Logger> logger;
  if (o.sink) {
    logger = std::make_unique<Logger>(o.columns, g.tick_ns(), o.log_period_ticks, *o.sink,
                                      o.pacing == Pacing::none ? FullPolicy::wait : FullPolicy::drop,
                                      o.pacing == Pacing::none ? 8192 : 1 << 16);
    Logger* lg = logger.get();
    // on the writer's thread while the run goes on, or on this one when the close fails
    logger->on_error = [&o, &events, &r, lg](const std::string& why) {
      if (o.on_log_error) o.on_log_error(why);
      const std::int64_t at = lg->error_tick();
      events.record({at < 0 ? r.ticks : at, "log-error", "",
                     why + (at < 0 ? "; the last rows may not be in the file" : "; the rows from this tick on are lost")});
    };
    logger->start();
  }
  const auto t0 = clock::now();
  events.watch_swaps(g);
  g.activate();
  if (o.on_start) o.on_start();
  if (o.service) o.service->start(&events);
  detail::TickRunner tr(g, r, logger.get(), events, g.spec().nan_is_fault, o.tap, o.stop);
  if (o.pacing != Pacing::none) {
    detail::run_paced(g, o, tr, r);
  } else {
    auto report = [&] {
      o.on_progress({static_cast<double>(r.ticks) * g.tick_s(), static_cast<double>(o.ticks) * g.tick_s(),
                     std::chrono::duration<double>(clock::now() - t0).count()});
    };
    bool reported = false;
    for (std::int64_t n = 0; n < o.ticks; ++n) {
      if (o.service) {
        o.service->on_tick_boundary();
        o.service->ticks.store(n, std::memory_order_relaxed);
      }
      if (!tr.run_one(n)) break;
      if (o.service) o.service->after_tick();
      // after one second of wall time, so that short runs report nothing
      if (o.on_progress && (n & 1023) == 1023 && std::chrono::duration<double>(clock::now() - t0).count() > 1.0) {
        report();
        reported = true;
      }
    }
    if (reported) report();
  }
  // the fault or the stop the loop ended with, now that the safe state is entered
  for (auto& e : r.events) events.record(std::move(e));
  r.events.clear();
  if (o.service) o.service->stop();
  g.deactivate();
  events.stop_watching();
  if (logger) {
    logger->stop();
    r.rows = logger->written();
    r.dropped = logger->dropped();
    r.log_error = logger->error();
    r.log_lost = logger->lost();
  }
  r.events = events.events();
  std::stable_sort(r.events.begin(), r.events.end(), [](const Event& a, const Event& b) { return a.tick < b.tick; });
  r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  return r;
}

}  // namespace pneuma
