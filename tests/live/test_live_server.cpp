// The live page's server under what a browser or a hostile local user may send: a request
// too large (431, 413) or malformed (400) gets a status line saying so; connections over
// the budget get 503 at once; out of descriptors, accepting pauses instead of spinning and
// the connections waiting meanwhile are served once descriptors are free again.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include "descriptor_limit.hpp"
#include "pneuma/base/listeners.hpp"
#include "pneuma/live/hub.hpp"
#include "pneuma/live/live_run.hpp"
#include "pneuma/live/server.hpp"

using namespace pneuma::live;
using Clock = std::chrono::steady_clock;

namespace {

class LiveServer : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions o;
    o.www_dir = www_dir();
    if (!std::filesystem::exists(o.chart_js)) GTEST_SKIP() << "no " << o.chart_js << " (apt-get install libjs-chart.js)";
    server_ = std::make_unique<Server>(hub_, o);
    server_->start();
  }
  void TearDown() override {
    if (server_) server_->stop();
  }
  int connect_tcp() const { return connect_tcp(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)); }
  // Connects `fd`, a socket of its own, to the server: -1 if it cannot.
  int connect_tcp(int fd) const {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(server_->port());
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd);
      return -1;
    }
    timeval tv{30, 0};  // a server that never answers fails the test, not hangs it
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    return fd;
  }
  // Everything the server sends until it closes (or the receive timeout).
  static std::string answer(int fd) {
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    return got;
  }
  std::string exchange(const std::string& request) const {
    const int fd = connect_tcp();
    if (fd < 0) return "no connection";
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    ::shutdown(fd, SHUT_WR);
    std::string got = answer(fd);
    ::close(fd);
    return got;
  }
  std::string host() const { return "127.0.0.1:" + std::to_string(server_->port()); }
  Hub hub_{{"a", "b"}, 16};
  std::unique_ptr<Server> server_;
};

std::string status_line(const std::string& response) { return response.substr(0, response.find("\r\n")); }

}  // namespace

TEST_F(LiveServer, AnOversizeHeaderIsAnswered431) {
  const std::string r = exchange("GET /?token=" + server_->token() + " HTTP/1.1\r\nHost: " + host() +
                                 "\r\nX-Pad: " + std::string(Server::kMaxHeader, 'x') + "\r\n\r\n");
  EXPECT_EQ(status_line(r), "HTTP/1.1 431 Request Header Fields Too Large") << r;
  EXPECT_NE(r.find("header is over 8192 bytes"), std::string::npos) << r;
}

TEST_F(LiveServer, AnOversizeBodyIsAnswered413) {
  const std::string r =
      exchange("POST /?token=" + server_->token() + " HTTP/1.1\r\nHost: " + host() +
               "\r\nContent-Length: " + std::to_string(Server::kMaxBody + 1) + "\r\n\r\n" + std::string(Server::kMaxBody + 1, 'x'));
  EXPECT_EQ(status_line(r), "HTTP/1.1 413 Payload Too Large") << r;
}

TEST_F(LiveServer, AMalformedRequestIsAnswered400) {
  for (const std::string bad : {"GET / HTTP/9.9\r\n\r\n", "GET\x01/ HTTP/1.1\r\n\r\n", "GET / HTTP/1.1\r\nNo colon here\r\n\r\n"}) {
    const std::string r = exchange(bad);
    EXPECT_EQ(status_line(r), "HTTP/1.1 400 Bad Request") << r;
  }
}

TEST_F(LiveServer, ConnectionsOverTheBudgetAreAnswered503AtOnce) {
  const int budget = pneuma::connection_budget(Server::kMaxConnections);
  std::vector<int> held;  // open, sending nothing: each holds a slot
  for (int i = 0; i < budget; ++i) held.push_back(connect_tcp());
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (server_->stats().connections < static_cast<std::uint64_t>(budget) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(server_->stats().connections, static_cast<std::uint64_t>(budget));
  for (int i = 0; i < 5; ++i) {
    const int extra = connect_tcp();
    ASSERT_GE(extra, 0);
    EXPECT_EQ(status_line(answer(extra)), "HTTP/1.1 503 Service Unavailable");
    ::close(extra);
  }
  EXPECT_EQ(server_->stats().over_budget, 5u);
  for (int fd : held) ::close(fd);
  while (server_->stats().connections > 0 && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(server_->stats().connections, 0u);
  // and a request is served again
  EXPECT_EQ(status_line(exchange("GET /app.js?token=" + server_->token() + " HTTP/1.1\r\nHost: " + host() + "\r\n\r\n")),
            "HTTP/1.1 200 OK");
}

TEST_F(LiveServer, AcceptingPausesWhenOutOfDescriptorsAndTheWaitingAreServedLater) {
  // The clients' sockets are made first; they connect once the descriptors have run out, so
  // that the server cannot have accepted them before.
  std::vector<int> waiting;
  for (int i = 0; i < 4; ++i) waiting.push_back(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  for (int fd : waiting) ASSERT_GE(fd, 0);
  const auto t0 = Clock::now();
  {
    pneuma::testing::DescriptorLimit out_of_descriptors;
    for (int fd : waiting) ASSERT_EQ(connect_tcp(fd), fd);
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (server_->stats().accept_pauses < 3 && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // A server that retries accept() at once fails thousands of times in 200 ms; one that
  // pauses kAcceptPause after each failure cannot have paused three times in less.
  const auto took = Clock::now() - t0;
  ASSERT_GE(server_->stats().accept_pauses, 3u);
  EXPECT_GE(took, 2 * pneuma::kAcceptPause);
  const std::string get = "GET /app.js?token=" + server_->token() + " HTTP/1.1\r\nHost: " + host() + "\r\nConnection: close\r\n\r\n";
  for (int fd : waiting) {
    ::send(fd, get.data(), get.size(), MSG_NOSIGNAL);
    EXPECT_EQ(status_line(answer(fd)), "HTTP/1.1 200 OK");
    ::close(fd);
  }
}
