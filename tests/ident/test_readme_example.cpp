// The README's identification example, run as a user runs it (in a fresh folder beside
// the repository's configs): every line succeeds, and its last command uses the fit the
// example has just written. main's last line checked configs/ident/servo_identified.yaml,
// which includes the committed identified.yaml, so it passed with or without the fit.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "graph_fixture.hpp"

namespace fs = std::filesystem;

namespace {

// The lines of the first ```sh block after `heading`, comments dropped.
std::vector<std::string> example(const std::string& readme, const std::string& heading) {
  std::istringstream in(readme);
  std::vector<std::string> lines;
  bool section = false, block = false;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("## ", 0) == 0) section = l == heading;
    if (!section) continue;
    if (l.rfind("```", 0) == 0) {
      if (block) break;
      block = l == "```sh";
      continue;
    }
    if (!block) continue;
    if (const auto hash = l.find("  #"); hash != std::string::npos) l.resize(hash);
    while (!l.empty() && l.back() == ' ') l.pop_back();
    if (!l.empty()) lines.push_back(l);
  }
  return lines;
}

// A line in `dir`, with build/bin/pneuma standing for this build's executable.
pneuma::testing::CliResult shell(const fs::path& dir, std::string line) {
  if (line.rfind("build/bin/pneuma ", 0) == 0) line = pneuma::testing::pneuma_exe() + line.substr(16);
  pneuma::testing::CliResult r;
  FILE* p = popen(("cd '" + dir.string() + "' && " + line + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(IdentReadme, TheExampleChecksTheFitItJustMade) {
  const auto lines = example(pneuma::testing::file_text(std::string(PNEUMA_SOURCE_DIR) + "/README.md"),
                             "## Identification and the rig");
  ASSERT_GE(lines.size(), 3u);
  const fs::path d = pneuma::testing::scratch_dir("readme_ident");
  fs::create_directory_symlink(std::string(PNEUMA_SOURCE_DIR) + "/configs", d / "configs");
  for (const auto& l : lines) {
    const auto r = shell(d, l);
    ASSERT_EQ(r.code, 0) << l << "\n" << r.out;
  }
  ASSERT_TRUE(fs::exists(d / "fit" / "identified.yaml"));
  // without the fit, the last command must fail: it is the fit it uses
  fs::remove(d / "fit" / "identified.yaml");
  const auto again = shell(d, lines.back());
  EXPECT_EQ(again.code, 1) << lines.back() << "\n" << again.out;
  EXPECT_NE(again.out.find("identified.yaml"), std::string::npos) << again.out;
}

}  // namespace
