// Graphs over two processes (pneuma run, twice at once):
//  - the wrist loop of configs/control/wrist_hammerstein.yaml split by configs/dds/
//    (plant + sensors + supervisor | controllers) in lockstep: each side's log equals, byte
//    for byte, the log of the single-process graph restricted to that side's signals
//    (no tick of delay: the plant side waits in tick n for the valves of tick n);
//  - a stalled publisher (SIGSTOP) trips the subscriber's paced graph: the fault comes
//    exactly one tick after the stale time has passed in the subscriber's own ticks, the
//    valves go to their safe state in the next logged row, the run exits 1 naming why.
// Each case has its own DDS domain. Wall-clock bounds are generous (load-independent).
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "pneuma/base/csv_table.hpp"
#include "dds_test_support.hpp"

namespace {

namespace t = pneuma::dds::testing;

const std::string kConfigs = std::string(PNEUMA_SOURCE_DIR) + "/configs/";

// An including graph that puts every dds block of `blocks` on `domain` and `transport`.
std::string on_domain(const std::string& include, const std::vector<std::string>& blocks, int domain,
                      const std::string& transport) {
  std::string y = "include: [" + include + "]\nblocks:\n";
  for (const auto& b : blocks)
    y += "  " + b + ": {params: {domain: " + std::to_string(domain) + ", transport: " + transport + "}}\n";
  return y;
}

std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "identical";
    if (la != lb || ga != gb) return "line " + std::to_string(line) + ":\n  split:  " + la + "\n  single: " + lb;
  }
}

const std::string kPlantSignals =
    "[angle.theta, ft.force, psens.pressure, sup.tripped, sup.reason, wrist.in_contact, wrist.x_env, wrist.air]";
const std::string kControlSignals = "[plan.theta, judge.contact, imp.x_r, imp.alpha, ang.p_ref, preg.switches]";

void split_equals_single(const std::string& transport, int domain) {
  const std::string dir = t::temp_dir("split_" + transport);
  t::write_file(dir + "/plant.yaml",
                on_domain(kConfigs + "dds/wrist_plant.yaml",
                          {"pub_angle", "pub_force", "pub_pressure", "sub_valves", "sub_torque"}, domain, transport));
  t::write_file(dir + "/control.yaml",
                on_domain(kConfigs + "dds/wrist_control.yaml",
                          {"sub_angle", "sub_force", "sub_pressure", "pub_valves", "pub_torque"}, domain, transport));
  const std::string single = kConfigs + "control/wrist_hammerstein.yaml";
  t::write_file(dir + "/single_plant.yaml", "include: [" + single + "]\nlog: {signals: " + kPlantSignals + "}\n");
  t::write_file(dir + "/single_control.yaml", "include: [" + single + "]\nlog: {signals: " + kControlSignals + "}\n");
  // 4 s: the first contact with the environment (and the HA's adaptation) is inside.
  const std::string dur = "4s";
  const pid_t control =
      t::spawn({PNEUMA_EXE, "run", dir + "/control.yaml", "--duration", dur, "--log", dir + "/control.csv"},
               dir + "/control.out");
  const pid_t plant = t::spawn({PNEUMA_EXE, "run", dir + "/plant.yaml", "--duration", dur, "--log", dir + "/plant.csv"},
                               dir + "/plant.out");
  EXPECT_EQ(t::wait_exit(plant, 600), 0) << t::read_file(dir + "/plant.out");
  EXPECT_EQ(t::wait_exit(control, 600), 0) << t::read_file(dir + "/control.out");
  for (const char* side : {"plant", "control"}) {
    const pid_t s = t::spawn({PNEUMA_EXE, "run", dir + "/single_" + side + ".yaml", "--duration", dur, "--log",
                              dir + "/single_" + side + ".csv"},
                             dir + "/single_" + side + ".out");
    ASSERT_EQ(t::wait_exit(s, 600), 0) << t::read_file(dir + "/single_" + side + ".out");
    const std::string split_log = t::read_file(dir + "/" + side + ".csv");
    const std::string single_log = t::read_file(dir + "/single_" + side + ".csv");
    EXPECT_GT(split_log.size(), 4000u * 20u) << side;  // 4001 rows, not an empty file
    EXPECT_TRUE(split_log == single_log) << side << ": " << first_difference(split_log, single_log);
  }
  // The loop did something worth comparing: the wrist touched the environment.
  EXPECT_NE(t::read_file(dir + "/plant.csv").find(",1,"), std::string::npos);
}

TEST(DdsBlocksListing, DepthDefaultsToTheKeepLast10OfRos2sDefaultProfile) {
  const std::string dir = t::temp_dir("listing");
  for (const char* type : {"dds.publish", "dds.subscribe"}) {
    const pid_t p = t::spawn({PNEUMA_EXE, "blocks", type}, dir + "/blocks.out");
    ASSERT_EQ(t::wait_exit(p, 60), 0);
    const std::string out = t::read_file(dir + "/blocks.out");
    EXPECT_NE(out.find("depth : integer  default 10  range [1, 4096]"), std::string::npos) << out;
  }
}

TEST(DdsSplit, WristLockstepOverSharedMemoryEqualsTheSingleProcessLog) { split_equals_single("shm", 31); }
TEST(DdsSplit, WristLockstepOverUdpLoopbackEqualsTheSingleProcessLog) { split_equals_single("udp", 32); }

TEST(DdsSplit, AStalledPublisherTripsTheSubscribersGraphToItsSafeState) {
  const std::string dir = t::temp_dir("stall");
  const std::string params = "domain: 33, transport: shm, message: float64_array, topic: /stall/duty, size: 8";
  t::write_file(dir + "/pub.yaml",
                "tick: 1ms\nduration: 120s\nrealtime: {overrun: catch_up}\nblocks:\n"
                "  pub: {type: dds.publish, params: {" +
                    params +
                    "},\n"
                    "        inputs: {u: [0.5, 0, 0.5, 0, 0.5, 0, 0.5, 0]}}\n");
  // stale 1 s = 1000 steps at 1 ms (a loaded machine can hold a paced process for 100 ms);
  // startup 60 s: the publisher may start late.
  t::write_file(dir + "/sub.yaml",
                "tick: 1ms\nduration: 120s\nrealtime: {overrun: catch_up}\nblocks:\n"
                "  sub: {type: dds.subscribe, params: {" +
                    params +
                    ", stale: 1s, startup: 60s}}\n"
                    "  pwm: {type: valve_pwm.pwm, inputs: {duty: sub.y}}\n"
                    "log: {signals: [sub.received, sub.age, sub.fresh, pwm.valves]}\n");
  const pid_t sub =
      t::spawn({PNEUMA_EXE, "run", dir + "/sub.yaml", "--pace", "--log", dir + "/sub.csv"}, dir + "/sub.out");
  const pid_t pub = t::spawn({PNEUMA_EXE, "run", dir + "/pub.yaml", "--pace"}, dir + "/pub.out");
  const t::Reaper reap_sub(sub), reap_pub(pub);  // a failed assertion leaves no process behind
  // Let samples flow for a while (until the subscriber has logged 500 of them).
  bool flowing = false;
  for (int i = 0; i < 6000 && !flowing; ++i) {
    t::sleep_ms(10);
    try {  // the log as it is being written (a last row cut short is left out)
      const pneuma::CsvTable log = pneuma::parse_csv(t::read_file(dir + "/sub.csv"), "sub.csv");
      flowing = log.column("sub.received").back() >= 500;
    } catch (const pneuma::InputError&) {
    }
  }
  ASSERT_TRUE(flowing) << t::read_file(dir + "/sub.out");
  kill(pub, SIGSTOP);  // the publisher's process stalls: alive, matched, silent
  const auto stalled = std::chrono::steady_clock::now();
  const int code = t::wait_exit(sub, 60);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stalled).count();
  kill(pub, SIGCONT);
  kill(pub, SIGTERM);
  t::wait_exit(pub, 30);

  EXPECT_EQ(code, 1);
  const std::string out = t::read_file(dir + "/sub.out");
  EXPECT_NE(out.find("dds.subscribe: stale data"), std::string::npos) << out;
  std::printf("[ report ] the stalled publisher tripped the subscriber %.2f s after it stopped\n", wall_s);

  const pneuma::CsvTable log = pneuma::read_csv(dir + "/sub.csv");
  const std::size_t n = log.rows();
  ASSERT_GE(n, 200u);
  const auto &age = log.column("sub.age"), &fresh = log.column("sub.fresh"), &received = log.column("sub.received");
  // The fault row: age 1001 (the first step past 1 s without a sample); every earlier
  // row is within the deadline; the last row (one tick later) is the safe state: every
  // inlet closed, every exhaust open.
  EXPECT_EQ(age[n - 2], 1001.0);
  EXPECT_EQ(fresh[n - 2], 0.0);
  std::size_t first = 0;
  while (first + 2 < n && received[first] == 0.0) ++first;
  for (std::size_t i = first; i + 2 < n; ++i) ASSERT_LE(age[i], 1000.0) << "row " << i;
  for (int k = 0; k < 8; ++k)
    EXPECT_EQ(log.column("pwm.valves[" + std::to_string(k) + "]")[n - 1], k % 2 == 0 ? 0.0 : 1.0) << "valve " << k;
}

}  // namespace
