// A measurement, not a test: how long endpoint discovery between pneuma's DDS links
// (Fast DDS, UDP on 127.0.0.1) and a Cyclone DDS program (cyclone_peer discover) takes,
// over several runs. Each run: the peer starts (its own process), pneuma's participant
// with a JointState writer and a Float64MultiArray reader is created in this one, and
// the time from the later of the two sides' creation to the last of the four matches
// (each side's reader and writer) is that run's discovery time.
//   dds_discovery_time [--runs N] [--pneuma-first] [--gap-ms G]
// --pneuma-first creates pneuma's side first and starts the peer G ms later (default:
// the peer first, pneuma's side G ms after; G = 0 by default).
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "dds_test_support.hpp"

namespace t = pneuma::dds::testing;

namespace {

double now_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double field(const std::string& out, const std::string& key) {
  const auto at = out.find(key + "=");
  return at == std::string::npos ? -1.0 : std::strtod(out.c_str() + at + key.size() + 1, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 20, gap_ms = 0;
  bool pneuma_first = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--gap-ms") == 0 && i + 1 < argc)
      gap_ms = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--pneuma-first") == 0)
      pneuma_first = true;
    else {
      std::fprintf(stderr, "usage: dds_discovery_time [--runs N] [--pneuma-first] [--gap-ms G]\n");
      return 2;
    }
  }
  const std::string dir = t::temp_dir("discovery_time");
  std::vector<double> times;
  for (int run = 0; run < runs; ++run) {
    const std::string domain = std::to_string(60 + run % 20);
    pneuma::dds::EndpointOptions w;
    w.participant.domain = static_cast<std::uint32_t>(60 + run % 20);
    w.participant.transport = pneuma::dds::Transport::udp;
    w.topic = "rt/bench/joint_states";
    w.layout.message = pneuma::dds::Message::joint_state;
    w.layout.size = 2;
    pneuma::dds::EndpointOptions r = w;
    r.topic = "rt/bench/array";
    r.layout.message = pneuma::dds::Message::float64_array;
    r.layout.size = 3;
    const std::string out_path = dir + "/peer" + std::to_string(run) + ".out";
    auto start_peer = [&] {
      return t::spawn({PNEUMA_CYCLONE_PEER, "discover", domain, w.topic, r.topic, "30"}, out_path);
    };
    pid_t peer = -1;
    std::unique_ptr<pneuma::dds::Writer> writer;
    std::unique_ptr<pneuma::dds::Reader> reader;
    double created = 0;
    if (!pneuma_first) peer = start_peer();
    if (!pneuma_first) t::sleep_ms(gap_ms);
    writer = std::make_unique<pneuma::dds::Writer>(w);
    reader = std::make_unique<pneuma::dds::Reader>(r);
    created = now_s();
    if (pneuma_first) {
      t::sleep_ms(gap_ms);
      peer = start_peer();
    }
    double writer_matched = -1, reader_matched = -1;
    const double end = now_s() + 30;
    while ((writer_matched < 0 || reader_matched < 0) && now_s() < end) {
      if (writer_matched < 0 && writer->matched() > 0) writer_matched = now_s();
      if (reader_matched < 0 && reader->counters().matched.load() > 0) reader_matched = now_s();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    const int code = t::wait_exit(peer, 40);
    const std::string out = t::read_file(out_path);
    writer.reset();
    reader.reset();
    const double peer_created = field(out, "created"), peer_rd = field(out, "reader_matched"),
                 peer_wr = field(out, "writer_matched");
    if (code != 0 || writer_matched < 0 || reader_matched < 0 || peer_rd < 0 || peer_wr < 0) {
      std::printf("run %2d: no full match within 30 s (peer exit %d)\n", run, code);
      continue;
    }
    const double t0 = std::max(created, peer_created);
    const double t1 = std::max({writer_matched, reader_matched, peer_rd, peer_wr});
    std::printf(
        "run %2d: %7.1f ms  (pneuma writer %+.1f, reader %+.1f; peer reader %+.1f, writer %+.1f ms; peer created %+.1f "
        "ms after pneuma)\n",
        run, (t1 - t0) * 1e3, (writer_matched - t0) * 1e3, (reader_matched - t0) * 1e3, (peer_rd - t0) * 1e3,
        (peer_wr - t0) * 1e3, (peer_created - created) * 1e3);
    std::fflush(stdout);
    times.push_back(t1 - t0);
    t::sleep_ms(200);
  }
  if (times.empty()) return 1;
  std::sort(times.begin(), times.end());
  auto q = [&](double p) { return times[static_cast<std::size_t>(p * static_cast<double>(times.size() - 1) + 0.5)]; };
  int under_50 = 0, over_500 = 0;
  for (double x : times) {
    under_50 += x < 0.05;
    over_500 += x > 0.5;
  }
  std::printf(
      "discovery over %zu runs: min %.1f ms, median %.1f ms, p90 %.1f ms, max %.1f ms; %d under 50 ms, %d over 500 "
      "ms\n",
      times.size(), q(0) * 1e3, q(0.5) * 1e3, q(0.9) * 1e3, q(1) * 1e3, under_50, over_500);
  return 0;
}
