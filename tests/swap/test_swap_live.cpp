// A live swap through the control socket while the graph runs paced to the wall clock:
// no missed tick, request → active within 2 ticks, refusals leave the running block.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "pneuma/core/control_server.hpp"

extern char** environ;
namespace fs = std::filesystem;

namespace {

TEST(SwapLive, ThroughTheSocketWithoutAMissedTick) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path graph = dir / "pneuma_live.yaml", log = dir / "pneuma_live.csv", sock = dir / "pneuma_live.sock";
  const fs::path events = dir / "pneuma_live.events.csv";
  std::ofstream(graph) << "include: [" << PNEUMA_SOURCE_DIR << "/configs/control/servo_conventional.yaml]\n"
                       << "duration: 2500ms\nrealtime: {overrun: catch_up}\n";
  fs::remove(events);
  const std::string exe = std::string(PNEUMA_BINARY_DIR) + "/bin/pneuma";
  std::vector<std::string> args = {exe, "run", graph.string(), "--pace", "-q", "--socket", sock.string(), "--log", log.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  for (int i = 0; i < 200 && !fs::exists(sock); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(sock));
  struct stat st {};
  ASSERT_EQ(::stat(sock.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));  // in contact (from 0.87 s)

  const std::string refused = pneuma::control_request(sock.string(), "swap imp basic.gain");
  EXPECT_NE(refused.find("error: swap of 'imp' to basic.gain refused: input 'u' (double) is not connected"),
            std::string::npos) << refused;
  const std::string ok = pneuma::control_request(
      sock.string(), "swap imp impedance.hammerstein K_d=10N/mm C_d=0.06N*s/mm M_d=1e-4N*s^2/mm");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(ok, m, std::regex(R"(^ok: swap imp .* at tick (\d+) \(requested at tick (\d+), active (\d+) ticks later\))")))
      << ok;
  const long at = std::stol(m[1]);
  EXPECT_LE(std::stol(m[3]), 2) << ok;  // request → active within 2 ticks
  const std::string status = pneuma::control_request(sock.string(), "status");
  EXPECT_NE(status.find("imp  impedance.hammerstein  (impedance 1.0.0)"), std::string::npos) << status;

  int wst = 0;
  waitpid(pid, &wst, 0);
  ASSERT_TRUE(WIFEXITED(wst));
  EXPECT_EQ(WEXITSTATUS(wst), 0);
  EXPECT_FALSE(fs::exists(sock));  // removed at the end of the run

  // every tick is in the log: t advances by exactly one tick per row
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  long rows = 0;
  double prev = -1;
  bool continuous = true;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    if (prev >= 0 && std::abs(t - prev - 0.001) > 1e-9) continuous = false;
    prev = t;
    ++rows;
  }
  EXPECT_EQ(rows, 2500);
  EXPECT_TRUE(continuous);
  std::ifstream ev(events);
  std::string etext((std::istreambuf_iterator<char>(ev)), {});
  EXPECT_NE(etext.find("," + std::to_string(at) + ",swap,imp,\"from impedance.conventional (impedance 1.0.0) to "
                       "impedance.hammerstein"),
            std::string::npos) << etext;
}

TEST(SwapLive, ClientReportsAMissingSocket) {
  const std::string a = pneuma::control_request("/nonexistent/pneuma.sock", "status");
  EXPECT_EQ(a.rfind("error: cannot connect to '/nonexistent/pneuma.sock'", 0), 0u) << a;
}

}  // namespace
