#include "pneuma/services/control_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "control_server_detail.hpp"
#include "control_socket.hpp"

namespace pneuma {

using Clock = std::chrono::steady_clock;

namespace {

int ms_until(Clock::time_point t, Clock::time_point now) {
  if (t <= now) return 0;
  return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(t - now).count()) + 1;
}

}  // namespace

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
  budget_ = connection_budget(kMaxClients);
  if (::pipe2(wake_, O_CLOEXEC) != 0) {
    ::close(fd_);
    ::unlink(path_.c_str());
    throw std::runtime_error("control socket: pipe failed");
  }
}

ControlServer::~ControlServer() {
  stop();
  for (auto& f : abandoned_)
    for (auto& p : f->plans) g_.retire(std::move(p));
  if (fd_ >= 0) ::close(fd_);
  for (int f : wake_)
    if (f >= 0) ::close(f);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISSOCK(st.st_mode) && st.st_ino == ino_) ::unlink(path_.c_str());
}

void ControlServer::start(EventLog* events) {
  log_ = events;
  thread_ = std::thread([this] { serve(); });
}

void ControlServer::stop() {
  if (!thread_.joinable()) return;
  // The stepping thread has ended: a batch it took and warmed but never reached a
  // boundary for goes back to "queued", so that the server answers "the run ended
  // before the swap was made" instead of waiting for a commit that cannot come.
  if (ready_ != nullptr) {
    ready_->claim.store(0, std::memory_order_release);
    ready_ = nullptr;
  }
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
    const bool paused = now < accept_after_;
    if (paused) {
      const int t = ms_until(accept_after_, now);
      timeout = timeout < 0 ? t : std::min(timeout, t);
    }
    p.assign({{fd_, static_cast<short>(paused ? 0 : POLLIN), 0}, {wake_[0], POLLIN, 0}});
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
        reply(*c, json_text(status()));
      }
      if (later < c->deadline) continue;
      if (c->state == Client::State::reading)
        reply_error(*c, "no whole request line within " + std::to_string(kRequestMs) + " ms");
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
    if (fd < 0) {
      if (accept_must_pause(errno)) {  // out of descriptors: serve the open ones, then try again
        ++counts_.pauses;
        accept_after_ = Clock::now() + kAcceptPause;
      }
      return;
    }
    std::string why;
    if (clients_.size() >= static_cast<std::size_t>(budget_)) {
      ++counts_.over_budget;
      const std::string busy = json_text({{"ok", false}, {"error", "busy: " + std::to_string(budget_) +
                                                                       " requests are being served; try again"}}) + "\n";
      [[maybe_unused]] auto n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      ::close(fd);
      continue;
    }
    auto c = std::make_unique<Client>();
    c->fd = fd;
    c->deadline = Clock::now() + std::chrono::milliseconds(kRequestMs);
    Client& ref = *c;
    clients_.push_back(std::move(c));
    if (!detail::peer_allowed(fd, "client", why)) reply_error(ref, "refused: " + why);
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
      reply_error(c, "request longer than " + std::to_string(kMaxLine) + " bytes");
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

void ControlServer::reply_error(Client& c, const std::string& why) { reply(c, json_text({{"ok", false}, {"error", why}})); }

}  // namespace pneuma
