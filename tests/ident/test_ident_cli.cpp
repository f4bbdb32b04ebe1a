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
#include "ident_graphs.hpp"
#include "pneuma/base/json.hpp"
#include "pneuma/ident/job.hpp"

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

// A parameter's value in summary.json (NaN when it is not there).
double json_value(const std::string& json, const std::string& name) {
  const auto j = nlohmann::json::parse(json);
  for (const auto& p : j.at("parameters"))
    if (p.at("name") == name) return p.at("value").get<double>();
  return std::nan("");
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

// A number with a unit was read as "1" + the text (from: 2s became 12 s,
// lever: 100mm 1.1 m, --x-scale 10mm 0.11, --fix x_e=17.453mm 0.117 m), silently.
TEST(IdentCli, NumbersWithUnitsMeanWhatTheySay) {
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_scale("10mm", "m", "--x-scale"), 0.01);
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_scale("mm", "m", "--x-scale"), 0.001);
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_scale("-1", "N", "--f-scale"), -1.0);
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_scale("1e3ms", "s", "t"), 1.0);
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_value("2s", "s", "from"), 2.0);
  EXPECT_DOUBLE_EQ(pneuma::ident::parse_value("100mm", "m", "lever"), 0.1);
  EXPECT_THROW(pneuma::ident::parse_scale("kg", "m", "--x-scale"), pneuma::InputError);
  EXPECT_THROW(pneuma::ident::parse_value("2kg", "s", "from"), pneuma::InputError);

  const fs::path d = scratch("units");
  const std::string log = excite_log().string();
  // a job file: the same fit as scale 0.1, lever 0.1 (main: K_e 0.909 N/mm, x_e 192 mm on
  // a 1.1 m circle, exit 0)
  std::ofstream(d / "job.yaml") << "model: linear\nfiles: [" << log << "]\nlever: 100mm\n"
                                << "columns: {x: {column: 'enc.theta[1]', scale: 100mm}, f: ft.force}\n"
                                << "fix: {M_e: 0}\nplots: false\nout: job\n";
  const auto job = pneuma_cmd("identify --job " + (d / "job.yaml").string());
  ASSERT_EQ(job.code, 0) << job.out;
  const std::string job_json = slurp(d / "job" / "summary.json");
  EXPECT_NEAR(json_value(job_json, "K_e"), 1e4, 200.0) << job_json;
  EXPECT_NEAR(json_value(job_json, "x_e"), 0.017453, 0.00035) << job_json;
  EXPECT_NE(slurp(d / "job" / "identified.yaml").find("on the 0.1 m circle"), std::string::npos);

  // the command line, from 2 s on, x_e held at its true value
  const auto r = pneuma_cmd("identify linear " + log + " --x 'enc.theta[1]' --x-scale 100mm --lever 100mm --fix M_e=0 " +
                            "--fix x_e=17.453mm --from 2s --no-plots --out " + (d / "cli").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string json = slurp(d / "cli" / "summary.json");
  EXPECT_NEAR(json_value(json, "K_e"), 1e4, 200.0) << json;
  EXPECT_DOUBLE_EQ(json_value(json, "x_e"), 0.017453) << json;
  // the fit starts at 2 s (less the half window of the differentiator)
  const pneuma::CsvTable fit = pneuma::read_csv((d / "cli" / "fit.csv").string());
  const double t0 = fit.columns.at(1).at(0);
  EXPECT_GE(t0, 2.0) << fit.names.at(1);
  EXPECT_LT(t0, 2.05) << fit.names.at(1);

  // a unit of the wrong kind is refused, naming both
  const auto bad = pneuma_cmd("identify linear " + log + " --x 'enc.theta[1]' --lever 100kg --out " + (d / "bad").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--lever: '100kg': unit 'kg' (mass) does not convert to 'm' (length)"), std::string::npos) << bad.out;
}

// Summary.json escaped only '"', '\' and newlines: a file name with a tab made
// JSON no parser reads.
TEST(IdentCli, TheSummaryIsJsonWhateverTheFileNames) {
  const fs::path d = scratch("names");
  const fs::path log = ident_test::hammerstein_log(d / "run\t\"7\" \\ b.csv", 6000);
  const auto r = pneuma_cmd("identify hammerstein '" + log.string() + "' --no-plots --out " + (d / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(slurp(d / "o" / "summary.json"))) << slurp(d / "o" / "summary.json");
  EXPECT_EQ(j["files"][0], log.string());
  EXPECT_EQ(j["model"], "hammerstein");
  EXPECT_TRUE(j["accepted"].get<bool>());
}

// A long record turned the progress line on even when stderr was a file.
TEST(IdentCli, NoProgressBarWithoutATerminal) {
  const fs::path d = scratch("progress");
  const fs::path log = ident_test::hammerstein_log(d / "long.csv", 60000);
  const auto quiet = pneuma_cmd("identify hammerstein " + log.string() + " --no-plots --out " + (d / "o").string());
  ASSERT_EQ(quiet.code, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find('\r'), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find("|step|"), std::string::npos) << quiet.out;
  // asked for, it is drawn anyway
  const auto asked = pneuma_cmd("identify hammerstein " + log.string() + " --progress --no-plots --out " + (d / "o").string());
  ASSERT_EQ(asked.code, 0) << asked.out;
  EXPECT_NE(asked.out.find("\ridentify "), std::string::npos) << asked.out;
  EXPECT_NE(asked.out.find("|step|"), std::string::npos) << asked.out;
}

// The job file is read through core's located tree: every error at once.
TEST(IdentCli, AJobFileReportsEveryErrorAtOnce) {
  const fs::path d = scratch("joberrors");
  const std::string f = (d / "job.yaml").string();
  std::ofstream(f) << "model: quadratic\nfiles: [a.csv]\nfrom: 2kg\nknots: 2\nknots: 3\nvalidaton: 0.2\n"
                   << "columns: {x: {column: a, scale: furlong}, q: b}\nplots: maybe\n";
  const auto r = pneuma_cmd("identify --job " + f);
  EXPECT_EQ(r.code, 1) << r.out;
  for (const std::string e :
       {":1:8: error: 'model' is 'quadratic'; accepted: linear, cubic, hammerstein",
        ":3:7: error: 'from': '2kg': unit 'kg' (mass) does not convert to 's' (time)",
        ":5:1: error: duplicate key 'knots' (first given at line 4)", ":6:1: error: unknown key 'validaton'",
        ":7:33: error: 'scale': 'furlong' is no scale to m", ":7:43: error: unknown column role 'q'",
        ":8:8: error: 'plots' must be true or false (got 'maybe')"})
    EXPECT_NE(r.out.find(f + e), std::string::npos) << e << "\n" << r.out;
}

// A time column scaled by zero or a negative number would make time stand still or run
// backwards: refused at the column, as any other bad value of the job file.
TEST(IdentCli, AJobFilesTimeScaleMustBePositive) {
  const fs::path d = scratch("timescale");
  const std::string f = (d / "job.yaml").string();
  for (const std::string scale : {"0", "-1ms"}) {
    std::ofstream(f) << "model: linear\nfiles: [a.csv]\ncolumns: {t: {column: time, scale: " << scale << "}, x: a}\n";
    pneuma::ident::Job job;
    try {
      pneuma::ident::read_job_file(f, job);
      ADD_FAILURE() << "scale " << scale << " was accepted";
    } catch (const pneuma::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(f + ":3:14: error: column 't': the scale must be positive"), std::string::npos)
          << e.what();
    }
  }
}

// identify reads its logs with pneuma's log reader: an MCAP record fits as its CSV does.
TEST(IdentCli, AnMcapLogFitsExactlyAsItsCsv) {
  const fs::path d = scratch("mcap");
  const std::string log = excite_log().string();
  const std::string mcap = (d / "excite.mcap").string();
  ASSERT_EQ(pneuma_cmd("log convert " + log + " " + mcap + " 2>/dev/null").code, 0);
  const std::string args = " --x 'enc.theta[1]' --x-scale 100mm --lever 100mm --fix M_e=0 --no-plots --out ";
  auto r = pneuma_cmd("identify linear " + log + args + (d / "csv").string());
  ASSERT_EQ(r.code, 0) << r.out;
  r = pneuma_cmd("identify linear " + mcap + args + (d / "mcap").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(json_value(slurp(d / "mcap" / "summary.json"), "K_e"), json_value(slurp(d / "csv" / "summary.json"), "K_e"));
  EXPECT_EQ(json_value(slurp(d / "mcap" / "summary.json"), "x_e"), json_value(slurp(d / "csv" / "summary.json"), "x_e"));
  EXPECT_GT(json_value(slurp(d / "mcap" / "summary.json"), "K_e"), 0.0);
}

// Without validation data there is no validation fit: said so, never "nan %".
TEST(IdentCli, NoValidationDataIsSaidNotPrintedAsNan) {
  const fs::path d = scratch("novalidation");
  const auto r = pneuma_cmd("identify linear " + excite_log().string() +
                            " --x 'enc.theta[1]' --x-scale 100mm --lever 100mm --fix M_e=0 --validation 0 --no-plots --out " +
                            (d / "o").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no validation data (validation: 0)"), std::string::npos) << r.out;
  const std::string yaml = slurp(d / "o" / "identified.yaml");
  ASSERT_FALSE(yaml.empty());
  EXPECT_EQ(yaml.find("nan"), std::string::npos) << yaml;
}
