#include "pneuma/core/control_server.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "pneuma/core/swap.hpp"
#include "pneuma/core/units.hpp"

namespace pneuma {

namespace {

sockaddr_un address(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.size() >= sizeof a.sun_path) throw std::runtime_error("control socket path too long: '" + path + "'");
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return a;
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream in(line);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

}  // namespace

ControlServer::ControlServer(Graph& g, std::string path) : g_(g), path_(std::move(path)) {
  const sockaddr_un a = address(path_);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) throw std::runtime_error("control socket '" + path_ + "': a file of another kind is there");
    int probe = ::socket(AF_UNIX, SOCK_STREAM, 0);
    const bool alive = ::connect(probe, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(probe);
    if (alive) throw std::runtime_error("control socket '" + path_ + "' is in use by another run");
    ::unlink(path_.c_str());
  }
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("control socket: ") + std::strerror(errno));
  const mode_t old = ::umask(0177);  // the socket is created 0600
  const int rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  ::umask(old);
  if (rc != 0 || ::listen(fd_, 4) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("control socket '" + path_ + "': " + why);
  }
  if (::pipe(wake_) != 0) throw std::runtime_error("control socket: pipe failed");
}

ControlServer::~ControlServer() {
  stop();
  if (fd_ >= 0) ::close(fd_);
  for (int f : wake_)
    if (f >= 0) ::close(f);
  ::unlink(path_.c_str());
}

void ControlServer::start() { thread_ = std::thread([this] { serve(); }); }

void ControlServer::stop() {
  if (!thread_.joinable()) return;
  const char c = 'x';
  [[maybe_unused]] auto n = ::write(wake_[1], &c, 1);
  thread_.join();
}

std::vector<Event> ControlServer::events() const {
  std::lock_guard<std::mutex> lock(events_mutex_);
  return events_;
}

void ControlServer::serve() {
  for (;;) {
    pollfd p[2] = {{fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    if (::poll(p, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (p[1].revents) return;
    if (!(p[0].revents & POLLIN)) continue;
    const int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) continue;
    std::string line;
    char buf[512];
    pollfd cp{c, POLLIN, 0};
    while (line.find('\n') == std::string::npos && line.size() < 65536 && ::poll(&cp, 1, 2000) > 0) {
      const ssize_t n = ::read(c, buf, sizeof buf);
      if (n <= 0) break;
      line.append(buf, static_cast<std::size_t>(n));
    }
    if (auto nl = line.find('\n'); nl != std::string::npos) line.resize(nl);
    std::string answer;
    try {
      answer = handle(line);
    } catch (const std::exception& e) {
      answer = std::string("error: ") + e.what();
    }
    answer += '\n';
    for (std::size_t off = 0; off < answer.size();) {
      const ssize_t n = ::write(c, answer.data() + off, answer.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    ::close(c);
  }
}

std::string ControlServer::handle(const std::string& line) {
  const auto w = words(line);
  if (w.empty()) return "error: empty request; expected swap, set or status";
  if (w[0] == "status") return status();
  if (w[0] == "swap") {
    if (w.size() < 3) return "error: usage: swap BLOCK TYPE [KEY=VALUE]... [library=PATH]";
    std::vector<std::string> kv;
    std::string library;
    for (std::size_t i = 3; i < w.size(); ++i) {
      if (w[i].rfind("library=", 0) == 0) library = w[i].substr(8);
      else kv.push_back(w[i]);
    }
    return do_swap(w[1], w[2] == "-" ? "" : w[2], kv, library, "swap");
  }
  if (w[0] == "set") {
    if (w.size() < 2) return "error: usage: set BLOCK.PARAM=VALUE...";
    std::string block;
    std::vector<std::string> kv;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const auto dot = w[i].find('.'), eq = w[i].find('=');
      if (dot == std::string::npos || eq == std::string::npos || dot > eq)
        return "error: set expects BLOCK.PARAM=VALUE, got '" + w[i] + "'";
      const std::string b = w[i].substr(0, dot);
      if (!block.empty() && b != block) return "error: one block per set request ('" + block + "' and '" + b + "')";
      block = b;
      kv.push_back(w[i].substr(dot + 1));
    }
    return do_swap(block, "", kv, "", "set");
  }
  return "error: unknown request '" + w[0] + "'; expected swap, set or status";
}

std::string ControlServer::do_swap(const std::string& block, const std::string& type, const std::vector<std::string>& kv,
                                   const std::string& library, const char* kind) {
  const std::int64_t requested = ticks.load();
  Diagnostics d;
  YNode params;
  params.type = YNode::Type::map;
  for (const auto& e : kv) {
    const auto eq = e.find('=');
    if (eq == std::string::npos || eq == 0) return "error: expected KEY=VALUE, got '" + e + "'";
    YNode v = parse_yaml(e.substr(eq + 1), "<request>", d);
    params.at_or_insert(e.substr(0, eq), {"<request>", 1, 1}) = v;
  }
  if (!d.empty()) return "error: " + d.list().front().message;
  std::unique_ptr<SwapPlan> plan = g_.prepare_swap(block, type, params, library, {"<request>", 1, 1}, d);
  if (!plan) return "error: " + d.list().front().message;
  if (!to_rt_.try_push(plan.get())) return "error: another swap is pending";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (plan->committed_tick.load(std::memory_order_acquire) < 0 && !plan->refused.load(std::memory_order_acquire)) {
    if (std::chrono::steady_clock::now() > deadline) {
      // the stepping thread is gone or stuck: take the plan back if it is still queued
      SwapPlan* back = nullptr;
      if (to_rt_.try_pop(back)) return "error: the graph is not running (no tick within 2 s)";
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  if (plan->refused.load()) {
    g_.retire(std::move(plan));
    return "error: refused: a block reports a safety trip (the running block stays); reset the trip first";
  }
  const std::int64_t at = plan->committed_tick.load();
  const std::string detail = "from " + plan->from + " to " + plan->to;
  std::ostringstream os;
  os << "ok: " << kind << " " << block << " " << detail << " at tick " << at << " (requested at tick " << requested
     << ", active " << (at - requested) << " ticks later)";
  std::string what = std::string(kind) == "set" ? "set" : "swap";
  std::string params_text;
  for (const auto& e : kv) params_text += " " + e;
  g_.retire(std::move(plan));
  {
    std::lock_guard<std::mutex> lock(events_mutex_);
    events_.push_back({at, what, block, detail + params_text});
  }
  return os.str();
}

void ControlServer::commit(SwapPlan& p) noexcept { g_.commit_swap(p); }

std::string ControlServer::status() const {
  std::ostringstream os;
  os << "ok: tick " << ticks.load() << ", t = " << format_seconds(ticks.load() * g_.tick_ns()) << " s, overruns "
     << overruns.load() << ", skipped " << skipped.load() << ", wake-up latency last "
     << static_cast<double>(last_wake_ns.load()) / 1e3 << " us, max " << static_cast<double>(max_wake_ns.load()) / 1e3
     << " us\n";
  for (int b : g_.schedule()) {
    const auto& inst = g_.blocks()[static_cast<std::size_t>(b)];
    os << "  " << inst.name << "  " << inst.type;
    if (inst.library) os << "  (" << inst.library->name() << " " << inst.library->version() << ")";
    os << "  period " << format_duration(inst.period_ticks * g_.tick_ns());
    if (inst.block && inst.block->tripped()) os << "  TRIPPED";
    os << "\n";
  }
  std::string s = os.str();
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string control_request(const std::string& socket_path, const std::string& line, int timeout_ms) {
  sockaddr_un a{};
  try {
    a = address(socket_path);
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what();
  }
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return "error: cannot connect to '" + socket_path + "': " + why + " (is a run with --socket going?)";
  }
  const std::string msg = line + "\n";
  [[maybe_unused]] auto w = ::write(fd, msg.data(), msg.size());
  std::string answer;
  char buf[4096];
  pollfd p{fd, POLLIN, 0};
  while (::poll(&p, 1, timeout_ms) > 0) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    answer.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (answer.empty()) return "error: no answer from '" + socket_path + "'";
  while (!answer.empty() && answer.back() == '\n') answer.pop_back();
  return answer;
}

}  // namespace pneuma
