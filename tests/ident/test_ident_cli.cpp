// `pneuma identify` as a user runs it: a log written by `pneuma run`, the fit, the files
// it writes, a graph that includes the parameter YAML, and the errors for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "graph_fixture.hpp"

namespace fs = std::filesystem;

namespace {

using pneuma::testing::pneuma_cmd;

std::string src(const std::string& rel) { return std::string(PNEUMA_SOURCE_DIR) + "/" + rel; }

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pneuma_ident_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

double json_value(const std::string& json, const std::string& name) {
  const std::regex re("\"name\": \"" + name + "\", \"value\": ([-0-9.e+]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return std::nan("");
  return std::stod(m[1]);
}

const fs::path& excite_log() {
  static const fs::path log = [] {
    const fs::path d = scratch("log");
    const auto r = pneuma_cmd("run " + src("configs/ident/servo_excite.yaml") + " --log " + (d / "excite.csv").string());
    EXPECT_EQ(r.code, 0) << r.out;
    return d / "excite.csv";
  }();
  return log;
}

}  // namespace

TEST(IdentCli, FitsALogWritesTheFilesAndAGraphUsesTheYaml) {
  const fs::path out = scratch("fit") / "out";
  const auto r = pneuma_cmd("identify linear " + excite_log().string() +
                            " --x 'enc.theta[1]' --x-scale 0.1 --lever 0.1 --fix M_e=0 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("K_e = "), std::string::npos) << r.out;
  for (const char* f : {"identified.yaml", "summary.json", "fit.csv", "fit.svg", "residuals.svg", "static.svg", "acf.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string json = slurp(out / "summary.json");
  EXPECT_NEAR(json_value(json, "K_e"), 1e4, 200.0) << json;
  EXPECT_NEAR(json_value(json, "C_e"), 50.0, 1.0) << json;
  EXPECT_NEAR(json_value(json, "x_e"), 0.017453, 0.00035) << json;

  // A graph including the YAML reproduces the experiment's force (within the 2 %).
  const fs::path graph = out / "replay.yaml";
  std::ofstream(graph) << "include: [" << src("configs/ident/servo_excite.yaml") << ", identified.yaml]\n"
                       << "duration: 3s\n";
  const auto check = pneuma_cmd("check " + graph.string());
  ASSERT_EQ(check.code, 0) << check.out;
  const auto truth = pneuma::testing::run_file(src("configs/ident/servo_excite.yaml"), 3.0);
  const auto replay = pneuma::testing::run_file(graph.string(), 3.0);
  const auto& ft = truth.column("servo.force");
  const auto& fr = replay.column("servo.force");
  double peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < ft.size(); ++i) {
    peak = std::max(peak, ft[i]);
    worst = std::max(worst, std::abs(ft[i] - fr[i]));
  }
  EXPECT_GT(peak, 50.0);
  EXPECT_LT(worst, 0.02 * peak);
}

TEST(IdentCli, TheCommittedGraphThatIncludesIdentifiedYamlLoads) {
  const auto r = pneuma_cmd("check " + src("configs/ident/servo_identified.yaml"));
  EXPECT_EQ(r.code, 0) << r.out;
  const auto run = pneuma::testing::run_file(src("configs/ident/servo_identified.yaml"), 0.5);
  EXPECT_FALSE(run.column("servo.force").empty());
}

TEST(IdentCli, JobFileRunsAndItsErrorsAreLocated) {
  const fs::path d = scratch("job");
  std::ofstream(d / "job.yaml") << "model: linear\nfiles: [" << excite_log().string() << "]\n"
                                << "columns: {x: {column: 'enc.theta[1]', scale: 0.1}, f: ft.force}\n"
                                << "fix: {M_e: 0}\nvalidation: 0.25\nlever: 0.1\nplots: false\nout: out\n";
  const auto ok = pneuma_cmd("identify --job " + (d / "job.yaml").string());
  ASSERT_EQ(ok.code, 0) << ok.out;
  EXPECT_TRUE(fs::exists(d / "out" / "identified.yaml"));
  EXPECT_FALSE(fs::exists(d / "out" / "fit.svg"));

  std::ofstream(d / "bad.yaml") << "model: linear\nfiles: [a.csv]\nvalidaton: 0.2\n";
  const auto bad = pneuma_cmd("identify --job " + (d / "bad.yaml").string());
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find((d / "bad.yaml").string() + ":3:1: error: unknown key 'validaton'"), std::string::npos) << bad.out;

  std::ofstream(d / "dup.yaml") << "model: linear\nknots: 2\nknots: 3\n";
  const auto dup = pneuma_cmd("identify --job " + (d / "dup.yaml").string());
  EXPECT_EQ(dup.code, 1) << dup.out;
  EXPECT_NE(dup.out.find("dup.yaml:3:1: error: duplicate key 'knots'"), std::string::npos) << dup.out;
}

TEST(IdentCli, BadInputAndUsage) {
  const fs::path d = scratch("bad");
  const std::string log = excite_log().string();
  auto missing = pneuma_cmd("identify linear " + log + " --x 'enc.theta[2]' --out " + (d / "o").string());
  EXPECT_EQ(missing.code, 1) << missing.out;
  EXPECT_TRUE(std::regex_search(missing.out, std::regex(log + R"(:1:1: error: no column 'enc.theta\[2\]')")))
      << missing.out;

  std::ofstream(d / "nan.csv") << "t,a,b\n0,1,2\n0.001,nan,2\n";
  auto nan = pneuma_cmd("identify linear " + (d / "nan.csv").string() + " --x a --f b");
  EXPECT_EQ(nan.code, 1);
  EXPECT_NE(nan.out.find("nan.csv:3:2: error: 'nan' in column 'a' is not finite"), std::string::npos) << nan.out;

  // Out of contact: the fit says how much contact data it needs.
  auto none = pneuma_cmd("identify linear " + log + " --x 'enc.theta[1]' --x-scale 0.1 --contact-threshold 500 --out " +
                         (d / "o").string());
  EXPECT_EQ(none.code, 1) << none.out;
  EXPECT_NE(none.out.find("too little contact data"), std::string::npos) << none.out;

  EXPECT_EQ(pneuma_cmd("identify").code, 2);
  EXPECT_EQ(pneuma_cmd("identify quadratic " + log).code, 2);
  EXPECT_EQ(pneuma_cmd("identify linear " + log + " --bogus").code, 2);
  const auto help = pneuma_cmd("identify --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--normalise"), std::string::npos);
}
