// The control socket under a flood of connections: a budget of connections (one more is
// answered "busy"), and accepting paused, not spun, when the process is out of descriptors;
// the connections waiting meanwhile are served once descriptors are free again.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "descriptor_limit.hpp"
#include "graph_fixture.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/base/listeners.hpp"
#include "pneuma/services/control_server.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::string graph_text() { return "tick: 1ms\nblocks:\n  s: {type: basic.step}\n  g: {type: basic.gain, inputs: {u: s.y}}\n"; }

// Connects `fd`, a socket of its own, to the control socket at `path`: -1 if it cannot.
int connect_socket(int fd, const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

int connect_to(const std::string& path) { return connect_socket(::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0), path); }

// The request, then everything the server sends until it closes. A server that answers
// "busy" and closes at once may do so before the request is sent (the send then fails with
// EPIPE): its line is read all the same.
std::string ask(int fd, const std::string& line) {
  const std::string l = line + "\n";
  [[maybe_unused]] const auto sent = ::send(fd, l.data(), l.size(), MSG_NOSIGNAL);
  std::string answer;
  char buf[4096];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) answer.append(buf, static_cast<std::size_t>(n));
  return answer;
}

std::uint64_t pauses(const pneuma::ControlServer& s) {
  return s.status()["control_socket"]["accept_pauses"].get<std::uint64_t>();
}

}  // namespace

TEST(Listeners, TheBudgetIsAnEighthOfALowDescriptorLimit) {
  rlimit saved{};
  ::getrlimit(RLIMIT_NOFILE, &saved);
  rlimit r = saved;
  r.rlim_cur = 80;
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &r), 0);
  EXPECT_EQ(pneuma::connection_budget(16), 10);
  EXPECT_EQ(pneuma::connection_budget(4), 4);
  r.rlim_cur = 4;
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &r), 0);
  EXPECT_EQ(pneuma::connection_budget(16), 1);
  ::setrlimit(RLIMIT_NOFILE, &saved);
  EXPECT_EQ(pneuma::connection_budget(16), saved.rlim_cur >= 128 ? 16 : static_cast<int>(saved.rlim_cur / 8));
}

TEST(Listeners, TheControlSocketPausesAcceptingWhenOutOfDescriptorsAndServesTheWaitingLater) {
  const std::string sock = (pneuma::testing::scratch_dir("listeners_pause") / "c.sock").string();
  auto g = pneuma::testing::load_yaml(graph_text());
  pneuma::ControlServer server(*g, sock);
  server.start();
  // The clients' sockets are made first; they connect once the descriptors have run out, so
  // that the server cannot have accepted them before.
  std::vector<int> waiting;
  for (int i = 0; i < 4; ++i) waiting.push_back(::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
  for (int fd : waiting) ASSERT_GE(fd, 0);
  // One request served before the descriptors run out: UBSan's vptr check (the asan
  // preset) reads /proc/self/maps the first time it meets a type, and without a descriptor
  // calls the object invalid; so the server's thread and its paths have met theirs.
  {
    const int first = connect_to(sock);
    ASSERT_GE(first, 0);
    EXPECT_NE(ask(first, R"({"op": "status"})").find("\"ok\":true"), std::string::npos);
    ::close(first);
  }
  ASSERT_EQ(pauses(server), 0u);
  const auto t0 = Clock::now();
  {
    pneuma::testing::DescriptorLimit out_of_descriptors;
    for (int fd : waiting) ASSERT_EQ(connect_socket(fd, sock), fd);
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (pauses(server) < 3 && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // A server that retries accept() at once fails thousands of times in 200 ms; one that
  // pauses kAcceptPause after each failure cannot have paused three times in less.
  const auto took = Clock::now() - t0;
  ASSERT_GE(pauses(server), 3u);
  EXPECT_GE(took, 2 * pneuma::kAcceptPause);
  for (int fd : waiting) {
    const auto a = pneuma::parse_json(ask(fd, R"({"op": "status"})"), {}, "the answer");
    EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
    ::close(fd);
  }
  server.stop();
}

TEST(Listeners, TheControlSocketAnswersBusyOverItsBudget) {
  const std::string sock = (pneuma::testing::scratch_dir("listeners_budget") / "c.sock").string();
  auto g = pneuma::testing::load_yaml(graph_text());
  pneuma::ControlServer server(*g, sock);
  server.start();
  // Connections that send nothing hold a slot each until their request's deadline; one
  // more then is busy (tried again, all anew, should the deadline pass first).
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  std::string answer;
  while (answer.find("busy") == std::string::npos && Clock::now() < deadline) {
    std::vector<int> held;
    for (int i = 0; i < pneuma::ControlServer::kMaxClients; ++i) held.push_back(connect_to(sock));
    const auto refused_before = server.status()["control_socket"]["over_budget"].get<std::uint64_t>();
    for (int tries = 0;
         tries < 50 && server.status()["control_socket"]["over_budget"].get<std::uint64_t>() == refused_before; ++tries) {
      const int extra = connect_to(sock);
      ASSERT_GE(extra, 0);
      answer = ask(extra, R"({"op": "status"})");
      ::close(extra);
      if (answer.find("busy") != std::string::npos) break;
    }
    for (int fd : held) ::close(fd);
  }
  EXPECT_NE(answer.find("\"ok\":false"), std::string::npos) << answer;
  EXPECT_NE(answer.find("busy: 16 requests are being served"), std::string::npos) << answer;
  EXPECT_GE(server.status()["control_socket"]["over_budget"].get<std::uint64_t>(), 1u);
  server.stop();
}
