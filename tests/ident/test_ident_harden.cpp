// `pneuma identify` and the log readers: identify refuses fits that are no model
// (exit 1, no identified.yaml), solver failures, options that would be silently ignored,
// and files that are not CSV logs; it reads a UTF-8 byte order mark and leaves out a last
// row that a killed run cut short, with a warning.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "graph_fixture.hpp"
#include "ident_graphs.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/base/csv_table.hpp"

namespace fs = std::filesystem;
using pneuma::testing::file_text;
using pneuma::testing::pneuma_cmd;

namespace {

fs::path scratch(const std::string& name) { return pneuma::testing::scratch_dir("identh_" + name); }

// A contact that is never excited: the position sits still (a 2 µm encoder noise), the
// force is 20 N plus sensor noise. No stiffness can be told from it.
fs::path unexcited_log(const fs::path& d) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nx(0.0, 2e-6), nf(0.0, 0.5);
  std::ofstream f(d / "flat.csv");
  f << "t,enc.x,ft.force\n";
  for (int k = 0; k < 4000; ++k) f << k * 0.001 << "," << 0.02 + nx(rng) << "," << 20.0 + nf(rng) << "\n";
  return d / "flat.csv";
}

fs::path hammerstein_log(const fs::path& d) { return ident_test::hammerstein_log(d / "ham.csv", 6000); }

TEST(IdentHarden, AFitBelowTheMinimumExitsOneAndWritesNoYaml) {
  const fs::path d = scratch("minfit");
  const fs::path log = unexcited_log(d);
  // an identified.yaml of an earlier fit in the folder must not pass for this one
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "identified.yaml") << "# Written by `pneuma identify` (linear model) from old.csv\nblocks: {}\n";
  const auto r = pneuma_cmd("identify linear " + log.string() + " --x enc.x --f ft.force --out " + (d / "out").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("pneuma identify: error: the fit is rejected: the fit on the validation data is"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("below the minimum of 50 % (--min-fit)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out" / "identified.yaml"));
  const auto summary = nlohmann::json::parse(file_text((d / "out" / "summary.json").string()));
  EXPECT_FALSE(summary["accepted"].get<bool>());
  EXPECT_EQ(summary["rejected"].get<std::string>().rfind("the fit on the validation data is", 0), 0u) << summary.dump();
  // a user who wants it anyway says so
  const auto forced = pneuma_cmd("identify linear " + log.string() + " --x enc.x --f ft.force --min-fit -100 --out " +
                                 (d / "forced").string());
  EXPECT_EQ(forced.code, 0) << forced.out;
  EXPECT_TRUE(fs::exists(d / "forced" / "identified.yaml"));
}

TEST(IdentHarden, AGoodFitStillPasses) {
  const fs::path d = scratch("good");
  const auto r = pneuma_cmd("identify hammerstein " + hammerstein_log(d).string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "out" / "identified.yaml"));
  EXPECT_TRUE(nlohmann::json::parse(file_text((d / "out" / "summary.json").string()))["accepted"].get<bool>());
}

TEST(IdentHarden, ASolverFailureExitsOne) {
  const fs::path d = scratch("failure");
  // C' = −1 cannot be simulated: every residual evaluation fails, Ceres ends in FAILURE
  const auto r = pneuma_cmd("identify hammerstein " + hammerstein_log(d).string() + " --fix C=-1 --out " + (d / "out").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("the fit is rejected: the solver failed: Residual and Jacobian evaluation failed"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out" / "identified.yaml"));
}

TEST(IdentHarden, OptionsThatWouldBeIgnoredAreRefused) {
  const fs::path d = scratch("opts");
  const std::string log = unexcited_log(d).string();
  for (const char* bad : {"--resample 0", "--resample -0.001", "--lowpass -1", "--lowpass 0", "--min-fit 101"}) {
    const auto r = pneuma_cmd("identify linear " + log + " --x enc.x --f ft.force " + bad + " --out " + (d / "o").string());
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.out;
  }
  std::ofstream(d / "job.yaml") << "model: linear\nfiles: [flat.csv]\ncolumns: {x: enc.x, f: ft.force}\nout: out\nresample: 0\n";
  const auto job = pneuma_cmd("identify --job " + (d / "job.yaml").string());
  EXPECT_EQ(job.code, 1) << job.out;
  EXPECT_NE(job.out.find("job.yaml:5:11: error: 'resample' must be a period > 0 s"), std::string::npos) << job.out;
}

TEST(IdentHarden, ByteOrderMarkHeaderOnlyAndNonFiles) {
  const fs::path d = scratch("files");
  const std::string log = file_text(hammerstein_log(d).string());
  std::ofstream(d / "bom.csv") << "\xEF\xBB\xBF" << log;
  const auto bom = pneuma_cmd("identify hammerstein " + (d / "bom.csv").string() + " --no-plots --out " + (d / "o").string());
  EXPECT_EQ(bom.code, 0) << bom.out;
  std::ofstream(d / "header.csv") << "t,imp.force_error,imp.dx\n";
  const auto header = pneuma_cmd("identify hammerstein " + (d / "header.csv").string() + " --out " + (d / "o").string());
  EXPECT_EQ(header.code, 1) << header.out;
  EXPECT_NE(header.out.find("header.csv:1:1: error: no data rows after the header (3 columns)"), std::string::npos)
      << header.out;
  const auto zero = pneuma::testing::pneuma_cmd_limited("identify hammerstein /dev/zero --out " + (d / "o").string());
  EXPECT_EQ(zero.code, 1) << zero.out;
  EXPECT_NE(zero.out.find("/dev/zero: error: CSV file '/dev/zero' is a character device, not a regular file"),
            std::string::npos)
      << zero.out;
  ASSERT_EQ(mkfifo((d / "pipe.csv").c_str(), 0600), 0);
  const auto fifo = pneuma::testing::pneuma_cmd_limited("identify hammerstein " + (d / "pipe.csv").string() + " --out " + (d / "o").string());
  EXPECT_EQ(fifo.code, 1) << fifo.out;
  EXPECT_NE(fifo.out.find("is a FIFO, not a regular file"), std::string::npos) << fifo.out;
}

// What a SIGKILL leaves: the writer's last row cut anywhere, even inside a number.
TEST(IdentHarden, ACutLastRowIsLeftOutWithAWarning) {
  const auto t = pneuma::parse_csv("t,a\n0,1\n0.001,2\n0.002,3.25\n0.003,4.1", "cut.csv");
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_DOUBLE_EQ(t.column("a").back(), 3.25);
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0].rfind("cut.csv:5: warning: the last row has no newline: it was cut short", 0), 0u) << t.warnings[0];
  const auto whole = pneuma::parse_csv("t,a\n0,1\n0.001,2\n", "whole.csv");
  EXPECT_EQ(whole.rows(), 2u);
  EXPECT_TRUE(whole.warnings.empty());
  // through the command: the fit goes on, the warning is printed
  const fs::path d = scratch("cut");
  const std::string log = file_text(hammerstein_log(d).string());
  std::ofstream(d / "cut.csv") << log.substr(0, log.size() - 7);
  const auto r = pneuma_cmd("identify hammerstein " + (d / "cut.csv").string() + " --no-plots --out " + (d / "o").string());
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("cut.csv:6001: warning: the last row has no newline"), std::string::npos) << r.out;
}

}  // namespace
