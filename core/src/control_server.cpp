#include "pneuma/core/control_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "control_socket.hpp"
#include "pneuma/core/units.hpp"

namespace pneuma {

using Clock = std::chrono::steady_clock;

namespace {

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream in(line);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

int ms_until(Clock::time_point t, Clock::time_point now) {
  if (t <= now) return 0;
  return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(t - now).count()) + 1;
}

}  // namespace

struct ControlServer::Client {
  enum class State { reading, waiting, writing, closed };
  int fd = -1;
  State state = State::reading;
  std::string in, out;
  std::size_t sent = 0;
  Clock::time_point deadline;
  bool wants_status = false;  // deferred while a swap is in flight
};

struct ControlServer::InFlight {
  std::unique_ptr<SwapPlan> plan;
  Client* client = nullptr;  // null once it hung up: the swap still completes
  std::int64_t requested = 0;
  std::string kind, block, params_text;
  Clock::time_point deadline;
};

ControlServer::ControlServer(Graph& g, std::string path) : g_(g), path_(std::move(path)) {
  const sockaddr_un a = detail::socket_address(path_);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) throw std::runtime_error("control socket '" + path_ + "': a file of another kind is there");
    int probe = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const bool alive = ::connect(probe, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
    ::close(probe);
    if (alive) throw std::runtime_error("control socket '" + path_ + "' is in use by another run");
    ::unlink(path_.c_str());  // left behind by a run that was killed
  }
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("control socket: ") + std::strerror(errno));
  const mode_t old = ::umask(0177);  // the socket is created 0600
  const int rc = ::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  ::umask(old);
  if (rc != 0 || ::listen(fd_, kMaxClients) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("control socket '" + path_ + "': " + why);
  }
  if (::stat(path_.c_str(), &st) == 0) ino_ = st.st_ino;
  if (::pipe2(wake_, O_CLOEXEC) != 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
    throw std::runtime_error("control socket: pipe failed");
  }
}

ControlServer::~ControlServer() {
  stop();
  for (auto& p : abandoned_) g_.retire(std::move(p));
  if (fd_ >= 0) ::close(fd_);
  for (int f : wake_)
    if (f >= 0) ::close(f);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISSOCK(st.st_mode) && st.st_ino == ino_) ::unlink(path_.c_str());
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
  std::vector<pollfd> p;
  for (;;) {
    const auto now = Clock::now();
    int timeout = -1;
    for (const auto& c : clients_)
      if (c->state == Client::State::reading || c->state == Client::State::writing) {
        const int t = ms_until(c->deadline, now);
        timeout = timeout < 0 ? t : std::min(timeout, t);
      }
    if (in_flight_) timeout = timeout < 0 ? 1 : std::min(timeout, 1);  // the commit comes at a tick boundary
    p.assign({{fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}});
    for (const auto& c : clients_)
      p.push_back({c->fd, static_cast<short>(c->state == Client::State::reading   ? POLLIN
                                             : c->state == Client::State::writing ? POLLOUT
                                                                                  : 0),
                   0});
    if (::poll(p.data(), p.size(), timeout) < 0 && errno != EINTR) break;
    if (p[1].revents) break;
    const std::size_t polled = clients_.size();
    for (std::size_t i = 0; i < polled; ++i) {
      Client& c = *clients_[i];
      const short ev = p[i + 2].revents;
      if (c.state == Client::State::reading && (ev & (POLLIN | POLLHUP | POLLERR))) read_from(c);
      else if (c.state == Client::State::writing && (ev & (POLLOUT | POLLHUP | POLLERR))) write_to(c);
      else if (c.state == Client::State::waiting && (ev & (POLLHUP | POLLERR))) c.state = Client::State::closed;
    }
    if (p[0].revents & POLLIN) accept_clients();
    poll_swap(false);
    const auto later = Clock::now();
    for (auto& c : clients_) {
      if (c->wants_status && !in_flight_) {
        c->wants_status = false;
        reply(*c, status());
      }
      if (later < c->deadline) continue;
      if (c->state == Client::State::reading)
        reply(*c, "error: no whole request line within " + std::to_string(kRequestMs) + " ms");
      else if (c->state == Client::State::writing)
        c->state = Client::State::closed;  // it does not read its answer: drop it
    }
    // closed clients go; a swap in flight for one of them completes without an answer
    for (auto it = clients_.begin(); it != clients_.end();) {
      if ((*it)->state != Client::State::closed) {
        ++it;
        continue;
      }
      if (in_flight_ && in_flight_->client == it->get()) in_flight_->client = nullptr;
      ::close((*it)->fd);
      it = clients_.erase(it);
    }
  }
  poll_swap(true);
  for (auto& c : clients_) {
    if (c->state == Client::State::writing) write_to(*c);  // one try, never blocking
    ::close(c->fd);
  }
  clients_.clear();
}

void ControlServer::accept_clients() {
  for (;;) {
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) return;
    std::string why;
    if (clients_.size() >= static_cast<std::size_t>(kMaxClients)) {
      const std::string busy = "error: busy: " + std::to_string(kMaxClients) + " requests are being served; try again\n";
      [[maybe_unused]] auto n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      ::close(fd);
      continue;
    }
    auto c = std::make_unique<Client>();
    c->fd = fd;
    c->deadline = Clock::now() + std::chrono::milliseconds(kRequestMs);
    Client& ref = *c;
    clients_.push_back(std::move(c));
    if (!detail::peer_allowed(fd, "client", why)) reply(ref, "error: refused: " + why);
  }
}

void ControlServer::read_from(Client& c) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n <= 0) {  // the client shut its side: what it sent is the request
      if (c.in.empty()) c.state = Client::State::closed;
      else request(c, c.in);
      return;
    }
    c.in.append(buf, static_cast<std::size_t>(n));
    if (const auto nl = c.in.find('\n'); nl != std::string::npos) {
      c.in.resize(nl);
      request(c, c.in);
      return;
    }
    if (c.in.size() > kMaxLine) {
      reply(c, "error: request longer than " + std::to_string(kMaxLine) + " bytes");
      return;
    }
  }
}

void ControlServer::write_to(Client& c) {
  while (c.sent < c.out.size()) {
    const ssize_t n = ::send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n <= 0) break;  // EPIPE, ECONNRESET: the client is gone
    c.sent += static_cast<std::size_t>(n);
  }
  c.state = Client::State::closed;
}

void ControlServer::reply(Client& c, const std::string& text) {
  c.out = text + "\n";
  c.sent = 0;
  c.state = Client::State::writing;
  c.deadline = Clock::now() + std::chrono::milliseconds(kAnswerMs);
  write_to(c);
}

void ControlServer::request(Client& c, const std::string& line) {
  c.state = Client::State::waiting;
  try {
    const auto w = words(line);
    if (w.empty()) return reply(c, "error: empty request; expected swap, set or status");
    if (w[0] == "status") {
      if (in_flight_) c.wants_status = true;  // answered once the swap is through
      else reply(c, status());
      return;
    }
    if (w[0] != "swap" && w[0] != "set") return reply(c, "error: unknown request '" + w[0] + "'; expected swap, set or status");
    if (in_flight_) return reply(c, "error: another swap is pending");
    if (w[0] == "swap") {
      if (w.size() < 3) return reply(c, "error: usage: swap BLOCK TYPE [KEY=VALUE]... [library=PATH]");
      std::vector<std::string> kv;
      std::string library;
      for (std::size_t i = 3; i < w.size(); ++i) {
        if (w[i].rfind("library=", 0) == 0) library = w[i].substr(8);
        else kv.push_back(w[i]);
      }
      return start_swap(c, w[1], w[2] == "-" ? "" : w[2], kv, library, "swap");
    }
    if (w.size() < 2) return reply(c, "error: usage: set BLOCK.PARAM=VALUE...");
    std::string block;
    std::vector<std::string> kv;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const auto dot = w[i].find('.'), eq = w[i].find('=');
      if (dot == std::string::npos || eq == std::string::npos || dot > eq)
        return reply(c, "error: set expects BLOCK.PARAM=VALUE, got '" + w[i] + "'");
      const std::string b = w[i].substr(0, dot);
      if (!block.empty() && b != block) return reply(c, "error: one block per set request ('" + block + "' and '" + b + "')");
      block = b;
      kv.push_back(w[i].substr(dot + 1));
    }
    start_swap(c, block, "", kv, "", "set");
  } catch (const std::exception& e) {
    reply(c, std::string("error: ") + e.what());
  }
}

void ControlServer::start_swap(Client& c, const std::string& block, const std::string& type,
                               const std::vector<std::string>& kv, const std::string& library, const char* kind) {
  const std::int64_t requested = ticks.load();
  Diagnostics d;
  YNode params;
  params.type = YNode::Type::map;
  for (const auto& e : kv) {
    const auto eq = e.find('=');
    if (eq == std::string::npos || eq == 0) return reply(c, "error: expected KEY=VALUE, got '" + e + "'");
    YNode v = parse_yaml(e.substr(eq + 1), "<request>", d);
    // an empty value would merge as "remove the key" and silently restore the default
    if (d.empty() && v.is_null())
      return reply(c, "error: '" + e + "' gives no value for '" + e.substr(0, eq) + "'; write KEY=VALUE (e.g. " +
                          e.substr(0, eq) + "=2)");
    params.at_or_insert(e.substr(0, eq), {"<request>", 1, 1}) = v;
  }
  if (!d.empty()) return reply(c, "error: " + d.list().front().message);
  std::unique_ptr<SwapPlan> plan = g_.prepare_swap(block, type, params, library, {"<request>", 1, 1}, d);
  if (!plan) return reply(c, "error: " + d.list().front().message);
  if (!to_rt_.try_push(plan.get())) {
    g_.retire(std::move(plan));
    return reply(c, "error: another swap is pending");
  }
  auto f = std::make_unique<InFlight>();
  f->plan = std::move(plan);
  f->client = &c;
  f->requested = requested;
  f->kind = kind;
  f->block = block;
  for (const auto& e : kv) f->params_text += " " + e;
  // a paced run commits at its next tick boundary: allow two ticks beyond two seconds
  f->deadline = Clock::now() + std::chrono::milliseconds(2000) + std::chrono::nanoseconds(2 * g_.tick_ns());
  in_flight_ = std::move(f);
}

// The in-flight swap, once the stepping thread committed or refused it, or given up on
// after its deadline (or when the run ends) if the stepping thread has not taken it.
void ControlServer::poll_swap(bool stopping) {
  while (in_flight_) {
    InFlight& f = *in_flight_;
    SwapPlan& p = *f.plan;
    std::string text;
    if (p.committed_tick.load(std::memory_order_acquire) >= 0) {
      const std::int64_t at = p.committed_tick.load();
      const std::string detail = "from " + p.from + " to " + p.to;
      std::ostringstream os;
      os << "ok: " << f.kind << " " << f.block << " " << detail << " at tick " << at << " (requested at tick "
         << f.requested << ", active " << (at - f.requested) << " ticks later)";
      text = os.str();
      {
        std::lock_guard<std::mutex> lock(events_mutex_);
        events_.push_back({at, f.kind == "set" ? "set" : "swap", f.block, detail + f.params_text});
      }
      g_.retire(std::move(f.plan));
    } else if (p.refused.load(std::memory_order_acquire)) {
      text = "error: refused: a block reports a safety trip (the running block stays); reset the trip first";
      g_.retire(std::move(f.plan));
    } else if (stopping || Clock::now() > f.deadline) {
      int expected = 0;
      if (!p.claim.compare_exchange_strong(expected, 2, std::memory_order_acq_rel)) {
        if (!stopping) return;  // the stepping thread has it: its result comes next
        continue;
      }
      text = stopping ? "error: the run ended before the swap was made"
                      : "error: the graph is not running (no tick boundary within 2 s); nothing was changed";
      abandoned_.push_back(std::move(f.plan));  // it may still sit in the queue
    } else {
      return;
    }
    Client* c = f.client;
    in_flight_.reset();
    if (c != nullptr) reply(*c, text);
  }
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

}  // namespace pneuma
