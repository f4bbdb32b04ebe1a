#include "pneuma/live/live_run.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <stdexcept>

#include "pneuma/services/describe.hpp"

namespace pneuma::live {

bool parse_listen(const std::string& text, std::string& address, unsigned short& port, std::string& why) {
  address = "127.0.0.1";
  port = 0;
  if (text.empty()) return true;
  std::string host = text, p;
  if (text.front() == '[') {  // [::1]:8080
    const auto close = text.find(']');
    if (close == std::string::npos) return why = "'" + text + "': a [ without ]", false;
    host = text.substr(1, close - 1);
    if (close + 1 < text.size()) {
      if (text[close + 1] != ':') return why = "'" + text + "': expected ':PORT' after ']'", false;
      p = text.substr(close + 2);
    }
  } else if (const auto c = text.rfind(':'); c != std::string::npos && text.find(':') == c) {
    host = text.substr(0, c);
    p = text.substr(c + 1);
  }
  // an IP literal (a name would need resolving, and the Host check compares literals)
  if (host.find_first_not_of("0123456789abcdefABCDEF.:") != std::string::npos)
    return why = "'" + text + "' is not ADDR:PORT with an IP address" +
                 (text.find('/') != std::string::npos || text.ends_with(".yaml")
                      ? " (a graph? write --live=ADDR:PORT, or --live after the graph)"
                      : ""),
           false;
  if (!host.empty()) address = host;
  if (!p.empty() || text.back() == ':') {
    if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos || std::stoi(p) > 65535)
      return why = "'" + text + "': the port is a number 0-65535 (0: a free port)", false;
    port = static_cast<unsigned short>(std::stoi(p));
  }
  return true;
}

std::string www_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share/pneuma/live/www";
    if (std::filesystem::exists(installed / "index.html", ec)) return installed.string();
  }
  return PNEUMA_LIVE_WWW_SOURCE_DIR;
}

namespace {

std::string value_text(const YNode* n) {
  if (n == nullptr) return "";
  const Json j = yaml_to_json(*n);
  return j.is_string() ? j.get<std::string>() : j.dump();
}

std::vector<SignalRef> every_signal(const Graph& g) {
  std::string why;
  auto s = g.signals("all", why);
  return s ? *s : std::vector<SignalRef>{};
}

Json param_json(const ParamInfo& p) {
  return {{"name", p.name}, {"kind", p.kind}, {"unit", p.unit}, {"default", p.def},
          {"range", p.range}, {"required", p.required}, {"doc", p.doc}};
}

}  // namespace

Json graph_info(const Graph& g) {
  Json blocks = Json::array();
  for (int b : g.schedule()) {
    const BlockInstance& inst = g.blocks()[static_cast<std::size_t>(b)];
    Json in = Json::array(), out = Json::array(), params = Json::array();
    for (const auto& p : inst.inputs) {
      const std::string from = p.src_block >= 0 ? g.blocks()[static_cast<std::size_t>(p.src_block)].name : "";
      in.push_back({{"name", p.name}, {"type", to_string(p.type)}, {"unit", p.unit}, {"source", p.source}, {"from", from}});
    }
    for (const auto& p : inst.outputs)
      out.push_back({{"name", p.name}, {"type", to_string(p.type)}, {"size", p.type.size}, {"unit", p.unit}});
    for (const auto& p : inst.params) {
      Json j = param_json(p);
      j["value"] = inst.param_values.is_map() ? value_text(inst.param_values.find(p.name)) : "";
      params.push_back(std::move(j));
    }
    blocks.push_back({{"name", inst.name},
                      {"type", inst.type},
                      {"order", inst.order},
                      {"period_s", static_cast<double>(inst.period_ticks * g.tick_ns()) / 1e9},
                      {"offset_s", static_cast<double>(inst.offset_ticks * g.tick_ns()) / 1e9},
                      {"inputs", std::move(in)},
                      {"outputs", std::move(out)},
                      {"params", std::move(params)}});
  }
  Json types = Json::array();
  for (const auto& [name, lib] : g.libraries())
    for (const auto& t : lib->types()) {
      const TypeDescription d = describe_type(*lib, t);
      Json params = Json::array();
      for (const auto& p : d.params) params.push_back(param_json(p));
      types.push_back({{"type", d.name}, {"doc", d.doc}, {"params", std::move(params)}});
    }
  // the columns of the graph's log section, and every role's signal as the columns that
  // hold it (an input role reads its source's column; a constant input has none)
  std::map<const void*, std::string> column_of;
  for (const SignalRef& s : every_signal(g)) column_of.emplace(s.ptr, s.name);
  Json logged = Json::array();
  if (!g.spec().log.all && !g.spec().log.signals.empty()) {
    Diagnostics quiet;
    for (const SignalRef& s : log_columns(g, quiet)) logged.push_back(s.name);
  }
  Json roles = Json::array();
  for (const RoleSpec& r : g.spec().roles) {
    Json columns = Json::array();
    if (const auto s = g.role_signals(r.name))
      for (const SignalRef& e : *s)
        if (const auto c = column_of.find(e.ptr); c != column_of.end()) columns.push_back(c->second);
    roles.push_back({{"name", r.name}, {"signal", r.signal}, {"columns", std::move(columns)}});
  }
  return {{"graph", g.spec().file}, {"tick_s", g.tick_s()}, {"blocks", std::move(blocks)}, {"types", std::move(types)},
          {"log_signals", std::move(logged)}, {"roles", std::move(roles)}};
}

PrivateSocket::PrivateSocket() {
  char tmpl[] = "/tmp/pneuma-live-XXXXXX";
  if (::mkdtemp(tmpl) == nullptr) throw std::runtime_error("--live-control: cannot make a private folder in /tmp");
  dir_ = tmpl;
  path_ = dir_ + "/control.sock";
}

PrivateSocket::~PrivateSocket() {
  ::unlink(path_.c_str());
  ::rmdir(dir_.c_str());
}

namespace {
std::vector<std::string> names_of(const std::vector<SignalRef>& s) {
  std::vector<std::string> n;
  for (const auto& r : s) n.push_back(r.name);
  return n;
}
}  // namespace

LiveRun::LiveRun(const Graph& g, const ServerOptions& o, const EventLog* events)
    : hub_(std::make_unique<Hub>(names_of(every_signal(g)), kRingRows)), sink_(*hub_) {
  const std::vector<SignalRef> cols = every_signal(g);
  hub_->info = graph_info(g);
  hub_->info["mode"] = "run";
  hub_->info["columns"] = hub_->columns();
  hub_->watch_events(events, g.tick_ns());
  sink_.set_tick_ns(g.tick_ns());
  // a row per 1/60 s of the run's time: what the page can draw
  const std::int64_t frame_ns = 1000000000 / 60;
  const std::int64_t period = std::max<std::int64_t>(1, (frame_ns + g.tick_ns() - 1) / g.tick_ns());
  hub_->info["tap_period_ticks"] = period;
  tap_ = std::make_unique<Logger>(cols, g.tick_ns(), period, sink_, FullPolicy::drop, 256);
  server_ = std::make_unique<Server>(*hub_, o);
}

LiveRun::~LiveRun() { stop(); }

void LiveRun::attach(RunOptions& ro) {
  ro.tap = tap_.get();
  hub_->watch_timing(ro.pacing == Pacing::none ? nullptr : &timing_);
  ro.timing_tap = ro.pacing == Pacing::none ? nullptr : &timing_;
}

void LiveRun::start() {
  tap_->start();
  server_->start();
  started_ = true;
}

void LiveRun::stop() {
  if (!started_) return;
  started_ = false;
  tap_->stop();
  server_->stop();
}

}  // namespace pneuma::live
