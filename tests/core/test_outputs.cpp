// Issue 14, item 4: no output path loses data. Every collision of an output with another
// output or with an input (the graph, an include, a loaded plugin), also through a link,
// is refused before anything is written; a write error is an error with its errno text.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "graph_fixture.hpp"
#include "pneuma/core/files.hpp"

namespace fs = std::filesystem;
using pneuma::testing::file_text;
using pneuma::testing::pneuma_cmd;

namespace {

fs::path scratch(const std::string& name) { return pneuma::testing::scratch_dir("outputs_" + name); }

const char* kGraph = "tick: 1ms\nduration: 50ms\nblocks:\n  w: {type: basic.sine, params: {frequency: 1Hz}}\n";

// Runs `args` (after `run GRAPH`) and checks it was refused before the run: exit 1, the
// message, and every file in `intact` unchanged.
void expect_refused(const fs::path& graph, const std::string& args, const std::string& message,
                    const std::vector<fs::path>& intact) {
  std::vector<std::string> before;
  for (const auto& f : intact) before.push_back(file_text(f.string()));
  const auto r = pneuma_cmd("run " + graph.string() + " -q " + args);
  EXPECT_EQ(r.code, 1) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  EXPECT_EQ(r.out.find("ran "), std::string::npos) << "the run started: " << r.out;
  for (std::size_t i = 0; i < intact.size(); ++i) EXPECT_EQ(file_text(intact[i].string()), before[i]) << intact[i];
}

TEST(Outputs, TheLogOntoTheGraphOrAnIncludeIsRefused) {
  const fs::path d = scratch("graph");
  std::ofstream(d / "base.yaml") << kGraph;
  std::ofstream(d / "g.yaml") << "include: [base.yaml]\nseed: 3\n";
  expect_refused(d / "g.yaml", "--log " + (d / "g.yaml").string(), "is the graph file", {d / "g.yaml"});
  expect_refused(d / "g.yaml", "--log " + (d / "base.yaml").string(), "is the graph file", {d / "base.yaml"});
  // the same file by another name
  expect_refused(d / "g.yaml", "--log " + (d / "." / "base.yaml").string(), "is the graph file", {d / "base.yaml"});
  fs::create_hard_link(d / "base.yaml", d / "hard.csv");
  expect_refused(d / "g.yaml", "--log " + (d / "hard.csv").string(), "is the graph file", {d / "base.yaml"});
}

TEST(Outputs, TwoOutputsOnOneFileAreRefused) {
  const fs::path d = scratch("two");
  std::ofstream(d / "g.yaml") << kGraph;
  const std::string log = (d / "run.csv").string();
  expect_refused(d / "g.yaml", "--log " + log + " --events " + log, "is the same file as the log", {});
  expect_refused(d / "g.yaml", "--pace --log " + log + " --stats " + log, "is the same file as the log", {});
  std::ofstream(d / "old.csv") << "precious\n";
  fs::create_symlink(d / "old.csv", d / "link.json");
  expect_refused(d / "g.yaml", "--pace --log " + (d / "old.csv").string() + " --stats " + (d / "link.json").string(),
                 "is a symbolic link to a regular file", {d / "old.csv"});
  EXPECT_FALSE(fs::exists(log));
}

TEST(Outputs, ALogThroughALinkIsRefusedAndTheTargetKept) {
  const fs::path d = scratch("link");
  std::ofstream(d / "g.yaml") << kGraph;
  std::ofstream(d / "data.csv") << "an earlier experiment\n";
  fs::create_symlink(d / "data.csv", d / "log.csv");
  expect_refused(d / "g.yaml", "--log " + (d / "log.csv").string(), "pneuma does not write through links",
                 {d / "data.csv"});
  fs::create_symlink(d / "nowhere" / "x.csv", d / "dangling.csv");
  expect_refused(d / "g.yaml", "--log " + (d / "dangling.csv").string(), "is a symbolic link to a missing file", {});
  fs::create_symlink(d / "g.yaml", d / "g.csv");
  expect_refused(d / "g.yaml", "--log " + (d / "g.csv").string(), "symbolic link", {d / "g.yaml"});
  // a link to a device is a stream, not a file to lose
  EXPECT_EQ(pneuma_cmd("run " + (d / "g.yaml").string() + " -q --log /dev/stdout > /dev/null").code, 0);
}

TEST(Outputs, TheLogOntoALoadedPluginIsRefused) {
  const fs::path d = scratch("plugin");
  fs::copy_file(std::string(PNEUMA_TEST_PLUGIN_DIR) + "/pneuma_test.so", d / "pneuma_test.so");
  std::ofstream(d / "g.yaml") << "tick: 1ms\nduration: 20ms\nplugin_paths: [.]\nblocks:\n"
                              << "  s: {type: basic.step}\n  c: {type: test.counted, inputs: {u: s.y}}\n";
  expect_refused(d / "g.yaml", "--log " + (d / "pneuma_test.so").string(), "is the loaded plugin library",
                 {d / "pneuma_test.so"});
  expect_refused(d / "g.yaml", "--log " + (d / "g.csv").string() + " --events " + (d / "pneuma_test.so").string(),
                 "is the loaded plugin library", {d / "pneuma_test.so"});
}

TEST(Outputs, UnwritablePlacesAndFullDevicesAreErrorsWithTheReason) {
  const fs::path d = scratch("full");
  std::ofstream(d / "g.yaml") << kGraph;
  const std::string g = (d / "g.yaml").string();
  auto stats = pneuma_cmd("run " + g + " -q --pace --stats /nonexistent/dir/s.json");
  EXPECT_EQ(stats.code, 1) << stats.out;
  EXPECT_NE(stats.out.find("'/nonexistent/dir/s.json': its folder does not exist"), std::string::npos) << stats.out;
  EXPECT_EQ(stats.out.find("ran "), std::string::npos) << stats.out;  // before the run
  auto full = pneuma_cmd("run " + g + " -q --pace --duration 20ms --stats /dev/full");
  EXPECT_EQ(full.code, 1) << full.out;
  EXPECT_NE(full.out.find("cannot write statistics file '/dev/full': No space left on device"), std::string::npos)
      << full.out;
  auto events = pneuma_cmd("run " + g + " -q --log " + (d / "x.csv").string() + " --events /dev/full");
  EXPECT_EQ(events.code, 1) << events.out;
  EXPECT_NE(events.out.find("cannot write events file '/dev/full': No space left on device"), std::string::npos)
      << events.out;
  auto log = pneuma_cmd("run " + g + " -q --log /dev/full");
  EXPECT_EQ(log.code, 1) << log.out;
  EXPECT_NE(log.out.find("cannot write log file '/dev/full': No space left on device"), std::string::npos) << log.out;
  auto dir = pneuma_cmd("run " + g + " -q --log " + d.string());
  EXPECT_EQ(dir.code, 1) << dir.out;
  EXPECT_NE(dir.out.find("is a directory"), std::string::npos) << dir.out;
  EXPECT_EQ(pneuma_cmd("run " + g + " -q --stats s.json").code, 2);  // statistics need a paced run
}

// A log that cannot grow (RLIMIT_FSIZE: the kernel's EFBIG) fails in the middle of a run:
// an error with the reason when it happens, an event row, exit 1; the run itself ends.
TEST(Outputs, ALogThatFailsDuringTheRunIsAnEventAndExitOne) {
  const fs::path d = scratch("efbig");
  std::ofstream(d / "g.yaml") << "tick: 1ms\nduration: 50s\nblocks:\n  w: {type: basic.sine, params: {frequency: 1Hz}}\n";
  const pid_t pid = fork();
  if (pid == 0) {
    rlimit fs{200000, 200000};
    setrlimit(RLIMIT_FSIZE, &fs);
    const std::string exe = pneuma::testing::pneuma_exe();
    const std::string out = (d / "out.txt").string(), log = (d / "log.csv").string(), ev = (d / "ev.csv").string();
    FILE* f = std::freopen(out.c_str(), "w", stderr);
    (void)f;
    execl(exe.c_str(), exe.c_str(), "run", (d / "g.yaml").c_str(), "-q", "--log", log.c_str(), "--events", ev.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const int code = pneuma::testing::wait_pneuma(pid, 60);
  const std::string out = file_text((d / "out.txt").string());
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("cannot write log file '" + (d / "log.csv").string() + "': File too large"), std::string::npos) << out;
  const std::string ev = file_text((d / "ev.csv").string());
  EXPECT_NE(ev.find(",log-error,,\"cannot write log file"), std::string::npos) << ev;
  // the rows that were written are whole
  const std::string log = file_text((d / "log.csv").string());
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log.back(), '\n');
  EXPECT_LE(log.size(), 200000u);
}

TEST(Outputs, CheckOutputPathsComparesFilesNotNames) {
  const fs::path d = scratch("unit");
  std::ofstream(d / "a") << "x";
  fs::create_directories(d / "sub");
  const auto now = pneuma::check_output_paths({{"the log", (d / "sub" / ".." / "a").string()}}, {{"the graph file", (d / "a").string()}});
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NE(now[0].find("is the graph file"), std::string::npos) << now[0];
  const auto fresh = pneuma::check_output_paths({{"the log", (d / "new.csv").string()}, {"the events file", (d / "sub" / ".." / "new.csv").string()}}, {});
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_NE(fresh[0].find("is the same file as the log"), std::string::npos) << fresh[0];
  EXPECT_TRUE(pneuma::check_output_paths({{"the log", "/dev/null"}, {"the events file", "/dev/null"}}, {}).empty());
}

}  // namespace
