// What the framework trusts. A rebuilt library is copied where
// no one else can plant a link; a file is inspected before any of its code can
// run; the control socket talks only to this user and root, both ways.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "graph_fixture.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/services/control_server.hpp"
#include "pneuma/runtime/swap.hpp"

namespace fs = std::filesystem;
using pneuma::testing::file_text;
using pneuma::testing::pneuma_cmd;

namespace {

const std::string kDir = PNEUMA_TEST_PLUGIN_DIR;
constexpr uid_t kNobody = 65534;

fs::path scratch(const std::string& name) { return pneuma::testing::scratch_dir("trust_" + name); }

std::string graph_text() {
  return "tick: 1ms\nplugin_paths: [" + kDir + "]\nblocks:\n  s: {type: basic.step}\n  c: {type: test.counted, inputs: {u: s.y}}\n";
}

// A copy made at TMPDIR/pneuma-PID-N-NAME would follow whatever link was there: links
// planted at every such name must leave their target alone.
TEST(Trust, ASwapCopyNeverFollowsAPlantedLink) {
  const fs::path tmp = scratch("plant");
  std::ofstream(tmp / "victim") << "precious\n";
  for (int n = 0; n < 64; ++n)
    fs::create_symlink(tmp / "victim", tmp / ("pneuma-" + std::to_string(::getpid()) + "-" + std::to_string(n) + "-pneuma_test.so"));
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  setenv("TMPDIR", tmp.c_str(), 1);
  auto g = pneuma::testing::load_yaml(graph_text());
  pneuma::Diagnostics d;
  auto plan = g->prepare_swap("c", "test.counted", {}, kDir + "/pneuma_test.so", {"<test>", 1, 1}, d);
  if (old) setenv("TMPDIR", saved.c_str(), 1);
  else unsetenv("TMPDIR");
  ASSERT_NE(plan, nullptr) << d.str();
  EXPECT_NE(plan->library->path().find(tmp.string() + "/pneuma-swap-"), std::string::npos) << plan->library->path();
  EXPECT_TRUE(file_text((tmp / "victim").string()) == "precious\n") << "the planted link's target was overwritten";
  // the private copy and its folder are gone once the library is mapped
  int left = 0;
  for (const auto& e : fs::directory_iterator(tmp)) left += e.path().filename().string().rfind("pneuma-swap-", 0) == 0;
  EXPECT_EQ(left, 0);
  g->retire(std::move(plan));
}

TEST(Trust, ASwapFromAFileThatIsNoLibrarySaysWhatItIs) {
  auto g = pneuma::testing::load_yaml(graph_text());
  for (const char* path : {"/bin/ls", "/etc/hostname", "/dev/zero", "/tmp"}) {
    pneuma::Diagnostics d;
    auto plan = g->prepare_swap("c", "test.counted", {}, path, {"<test>", 1, 1}, d);
    EXPECT_EQ(plan, nullptr);
    ASSERT_EQ(d.size(), 1u) << path;
    const std::string m = d.list()[0].message;
    EXPECT_EQ(m.find("Bad file descriptor"), std::string::npos) << m;
    const std::string p = path;
    const std::string want = p == "/bin/ls"         ? "is not a pneuma plugin: it exports no pneuma_plugin_entry"
                             : p == "/etc/hostname" ? "is not a pneuma plugin: it is not an ELF file"
                             : p == "/dev/zero"     ? "is a character device, not a shared library"
                                                    : "is a directory, not a shared library";
    EXPECT_NE(m.find(want), std::string::npos) << m;
  }
}

// The crafted library's constructor writes a mark when it runs.
TEST(Trust, CheckNeverRunsTheCodeOfALibraryThatIsNoPlugin) {
  const fs::path d = scratch("crafted");
  const fs::path mark = d / "mark";
  std::ofstream(d / "g.yaml") << "tick: 1ms\nplugin_paths: [" << kDir << "/crafted]\nblocks:\n  x: {type: crafted.gain}\n";
  std::ofstream(d / "u.yaml") << "tick: 1ms\nplugin_paths: [" << kDir << "/crafted]\nblocks:\n  x: {type: nosuch.gain}\n";
  setenv("PNEUMA_CRAFTED_MARK", mark.c_str(), 1);
  for (const char* g : {"g.yaml", "u.yaml"}) {
    const auto r = pneuma_cmd("check " + (d / g).string());
    EXPECT_EQ(r.code, 1) << r.out;
    if (std::string(g) == "g.yaml") {
      EXPECT_NE(r.out.find("pneuma_crafted.so' is not a pneuma plugin: it exports no pneuma_plugin_entry"), std::string::npos)
          << r.out;
    }
    EXPECT_FALSE(fs::exists(mark)) << "the crafted constructor ran during `check " << g << "`";
  }
  // a plain dlopen does run it: the mark works, so its absence above means something
  void* h = dlopen((kDir + "/crafted/pneuma_crafted.so").c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(h, nullptr) << dlerror();
  dlclose(h);
  unsetenv("PNEUMA_CRAFTED_MARK");
  EXPECT_TRUE(fs::exists(mark));
}

TEST(Trust, APluginEveryUserMayWriteIsRefused) {
  const fs::path d = scratch("writable");
  fs::copy_file(kDir + "/pneuma_test.so", d / "pneuma_test.so");
  fs::permissions(d / "pneuma_test.so", fs::perms::all);
  std::ofstream(d / "g.yaml") << "tick: 1ms\nplugin_paths: [.]\nblocks:\n  s: {type: basic.step}\n  c: {type: test.counted, inputs: {u: s.y}}\n";
  const auto r = pneuma_cmd("check " + (d / "g.yaml").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("every user may write it (mode 777)"), std::string::npos) << r.out;
  fs::permissions(d / "pneuma_test.so", fs::perms::others_write, fs::perm_options::remove);
  EXPECT_EQ(pneuma_cmd("check " + (d / "g.yaml").string()).code, 0);
}

// Client side: a listener of another user at the path gets no request.
TEST(Trust, TheClientRefusesAListenerOfAnotherUser) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to run a listener as another user";
  const fs::path d = scratch("foreign");
  fs::permissions(d, fs::perms::all);
  const std::string sock = (d / "s.sock").string();
  int ready[2], got[2];
  ASSERT_EQ(pipe(ready), 0);
  ASSERT_EQ(pipe(got), 0);
  const pid_t pid = fork();
  if (pid == 0) {  // the foreign listener: answers "ok" to anything, reports what it read
    if (setgid(kNobody) != 0 || setuid(kNobody) != 0) _exit(2);
    const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strcpy(a.sun_path, sock.c_str());
    if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(s, 1) != 0) _exit(3);
    [[maybe_unused]] auto w = ::write(ready[1], "r", 1);
    const int c = ::accept(s, nullptr, nullptr);
    char buf[256];
    const ssize_t n = ::read(c, buf, sizeof buf);
    [[maybe_unused]] auto s2 = ::send(c, "ok: swapped\n", 12, MSG_NOSIGNAL);
    [[maybe_unused]] auto w2 = ::write(got[1], n > 0 ? "y" : "n", 1);
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  const std::string answer = pneuma::control_request(
      sock, R"({"op": "swap", "block": "imp", "type": "impedance.hammerstein", "library": "/tmp/evil.so"})", 2000);
  EXPECT_EQ(answer.rfind("error: refused to talk to '" + sock + "': the listener (pid ", 0), 0u) << answer;
  EXPECT_NE(answer.find("runs as uid 65534"), std::string::npos) << answer;
  ASSERT_EQ(::read(got[0], &c, 1), 1);
  EXPECT_EQ(c, 'n') << "the request reached the foreign listener";
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

// Server side: a client of another user is answered with a refusal (the socket
// is 0600; made reachable here to play a misconfigured folder).
TEST(Trust, TheServerRefusesAClientOfAnotherUser) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to connect as another user";
  const fs::path d = scratch("server");
  fs::permissions(d, fs::perms::all);
  const std::string sock = (d / "s.sock").string();
  auto g = pneuma::testing::load_yaml(graph_text());
  pneuma::ControlServer server(*g, sock);
  server.start();
  ASSERT_EQ(::chmod(sock.c_str(), 0666), 0);
  int got[2];
  ASSERT_EQ(pipe(got), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    if (setgid(kNobody) != 0 || setuid(kNobody) != 0) _exit(2);
    const std::string a = pneuma::control_request(sock, R"({"op": "status"})", 2000);
    [[maybe_unused]] auto w = ::write(got[1], a.data(), std::min<std::size_t>(a.size(), 4000));
    _exit(0);
  }
  close(got[1]);
  std::string answer;
  char buf[4096];
  for (ssize_t n; (n = ::read(got[0], buf, sizeof buf)) > 0;) answer.append(buf, static_cast<std::size_t>(n));
  waitpid(pid, nullptr, 0);
  server.stop();
  // (the client, nobody, accepts a root listener: root is trusted; the server refuses it)
  const auto a = nlohmann::json::parse(answer);
  EXPECT_FALSE(a["ok"].get<bool>()) << answer;
  const std::string why = a["error"].get<std::string>();
  EXPECT_EQ(why.rfind("refused: the client (pid ", 0), 0u) << answer;
  EXPECT_NE(why.find("runs as uid 65534; only uid 0"), std::string::npos) << answer;
}

}  // namespace
