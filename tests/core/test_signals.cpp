// SIGINT, SIGTERM, SIGHUP (a closed terminal or ssh session) and SIGQUIT stop a run
// cleanly: exit code 1, the reason naming the signal on stderr and in the events file,
// and a log that holds every tick that ran, each row complete.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "graph_fixture.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

void stop_with(int sig, const std::string& name) {
  const fs::path log = fs::temp_directory_path() / ("pneuma_sig_" + std::to_string(sig) + ".csv");
  const fs::path events = fs::temp_directory_path() / ("pneuma_sig_" + std::to_string(sig) + ".events.csv");
  fs::remove(events);
  fs::remove(log);
  const fs::path err = fs::temp_directory_path() / ("pneuma_sig_" + std::to_string(sig) + ".err");
  const std::string exe = pneuma::testing::pneuma_exe();
  const std::string graph = std::string(PNEUMA_SOURCE_DIR) + "/configs/examples/demo.yaml";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> args = {exe, "run", graph, "--duration", "100000s", "--log", log.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  // Signal only once the run is under way (its handlers are in place once rows reach the
  // log): a fixed sleep raced the start-up on a loaded machine, where the default action
  // of the signal killed the process before pneuma had installed its handlers.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline && !(fs::exists(log, ec) && fs::file_size(log, ec) > 100000))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  posix_spawn_file_actions_destroy(&fa);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);

  std::ifstream e(err);
  std::string stderr_text((std::istreambuf_iterator<char>(e)), {});
  EXPECT_NE(stderr_text.find("stopped by " + name + " at t = "), std::string::npos) << stderr_text;
  const auto ticks_pos = stderr_text.find("ran ");
  ASSERT_NE(ticks_pos, std::string::npos) << stderr_text;
  const long long ticks = std::stoll(stderr_text.substr(ticks_pos + 4));
  EXPECT_GT(ticks, 1000);

  std::ifstream in(log);
  std::string line, last;
  long long rows = -1;  // header
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, ticks);  // every tick that ran is in the log
  EXPECT_EQ(std::count(last.begin(), last.end(), ','), 5);  // and the last row is whole

  std::ifstream ev(events);
  std::string etext((std::istreambuf_iterator<char>(ev)), {});
  EXPECT_NE(etext.find(",stop,,\"stopped by " + name + " at t = "), std::string::npos) << etext;
}

TEST(Signals, SigintFlushesTheWholeLog) { stop_with(SIGINT, "SIGINT"); }
TEST(Signals, SigtermFlushesTheWholeLog) { stop_with(SIGTERM, "SIGTERM"); }
TEST(Signals, SighupIsAStopLikeSigterm) { stop_with(SIGHUP, "SIGHUP"); }
TEST(Signals, SigquitIsAStopLikeSigterm) { stop_with(SIGQUIT, "SIGQUIT"); }

}  // namespace
