// NetFtLink against a UDP test double of the Net F/T box on 127.0.0.1 (never any other
// address): bias and start requests, a lost record, a reordered one, wrong sizes.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "rig/netft_link.hpp"

namespace pneuma::rig {
namespace {

std::vector<std::uint8_t> record(std::uint32_t seq, std::int32_t fx_counts) {
  std::vector<std::uint8_t> d(36, 0);
  for (int b = 0; b < 4; ++b) d[b] = static_cast<std::uint8_t>(seq >> (24 - 8 * b));
  for (int b = 0; b < 4; ++b) d[12 + b] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(fx_counts) >> (24 - 8 * b));
  return d;
}

struct FakeBox {
  int fd = -1;
  unsigned short port = 0;
  FakeBox() {
    fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t n = sizeof a;
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
    timeval tv{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~FakeBox() { close(fd); }
  /// The next request: its command, or -1 on timeout or a malformed request.
  int receive(sockaddr_in& from) {
    std::uint8_t b[64];
    socklen_t n = sizeof from;
    const ssize_t r = recvfrom(fd, b, sizeof b, 0, reinterpret_cast<sockaddr*>(&from), &n);
    if (r != 8 || b[0] != 0x12 || b[1] != 0x34) return -1;
    return (b[2] << 8) | b[3];
  }
  void send(const sockaddr_in& to, const std::vector<std::uint8_t>& d) {
    sendto(fd, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
};

TEST(RigNetFt, LossReorderingAndWrongSizesAreCountedAndDropped) {
  FakeBox box;
  NetFtOptions o;
  o.address = "127.0.0.1";
  o.port = box.port;
  o.counts_per_force = 1000;
  o.restart_s = 5.0;  // no repeated start request during the test
  NetFtLink link(o);
  link.start();
  sockaddr_in host{};
  ASSERT_EQ(box.receive(host), 0x0042) << "bias first";
  ASSERT_EQ(box.receive(host), 0x0002) << "then start streaming";
  const std::uint32_t order[] = {1, 2, 3, 5, 3, 6};  // 4 lost, the second 3 late
  for (std::uint32_t s : order) box.send(host, record(s, static_cast<std::int32_t>(1000 * s)));
  box.send(host, std::vector<std::uint8_t>(30, 0));
  box.send(host, std::vector<std::uint8_t>(40, 0));
  box.send(host, record(7, 7000));
  std::vector<double> fx;
  FtSample s;
  for (int i = 0; i < 2000 && fx.size() < 6; ++i) {
    while (link.samples().try_pop(s)) fx.push_back(s.wrench[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(fx, (std::vector<double>{1, 2, 3, 5, 6, 7}));
  const auto& c = link.counters();
  EXPECT_EQ(c.records.load(), 6);
  EXPECT_EQ(c.lost.load(), 1);
  EXPECT_EQ(c.reordered.load(), 1);
  EXPECT_EQ(c.bad_size.load(), 2);
  link.stop();
  EXPECT_EQ(box.receive(host), 0x0000) << "stop streaming on stop()";
}

TEST(RigNetFt, StartRequestIsRepeatedAfterSilence) {
  FakeBox box;
  NetFtOptions o;
  o.address = "127.0.0.1";
  o.port = box.port;
  o.bias = false;
  o.restart_s = 0.02;
  NetFtLink link(o);
  link.start();
  sockaddr_in host{};
  int starts = 0;
  for (int i = 0; i < 3; ++i) starts += box.receive(host) == 0x0002;  // the first one "lost"
  EXPECT_EQ(starts, 3);
  box.send(host, record(1, 0));
  for (int i = 0; i < 2000 && link.counters().records.load() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(link.counters().records.load(), 1);
}

TEST(RigNetFt, RefusesAHostName) {
  NetFtOptions o;
  o.address = "netft.local";
  NetFtLink link(o);
  EXPECT_THROW(link.start(), std::runtime_error);
}

}  // namespace
}  // namespace pneuma::rig
