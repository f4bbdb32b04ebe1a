// Every file in tests/core/bad/ is a graph with one or more mistakes; its header lines
// "# expect: LINE:COL: phrase" give each error the loader must report: the exact line
// and column and a phrase of the message. No other error may be reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "graph_fixture.hpp"

namespace fs = std::filesystem;

namespace {

struct Expectation {
  int line, col;
  std::string phrase;
};

std::vector<std::string> bad_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(fs::path(PNEUMA_SOURCE_DIR) / "tests/core/bad"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Expectation> expectations(const std::string& file) {
  std::ifstream in(file);
  std::vector<Expectation> out;
  std::string line;
  const std::regex re(R"(^# expect: (\d+):(\d+): (.*)$)");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, re)) out.push_back({std::stoi(m[1]), std::stoi(m[2]), m[3]});
  }
  return out;
}

class BadInput : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInput, ReportsExactLocationAndMessage) {
  const std::string file = GetParam();
  const auto expected = expectations(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";
  const auto diags = pneuma::testing::check_file(file);
  std::string got;
  for (const auto& d : diags) got += d.str() + "\n";
  EXPECT_EQ(diags.size(), expected.size()) << got;
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& d : diags)
      found = found || (d.loc.line == e.line && d.loc.col == e.col && d.loc.file == file &&
                        d.message.find(e.phrase) != std::string::npos);
    EXPECT_TRUE(found) << "expected " << e.line << ":" << e.col << ": " << e.phrase << "\ngot:\n" << got;
  }
}

std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = fs::path(info.param).stem().string();
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Files, BadInput, ::testing::ValuesIn(bad_files()), case_name);

TEST(BadInput, AtLeastFifteenCases) { EXPECT_GE(bad_files().size(), 15u); }

TEST(BadInput, SetWithUnknownBlockIsReported) {
  pneuma::LoadOptions o;
  o.sets = {"nosuch.k=2"};
  const auto d = pneuma::testing::check_yaml("tick: 1ms\nblocks:\n  a: {type: basic.sine}\n", o);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].loc.file, "<command line>");
  EXPECT_NE(d[0].message.find("no block named 'nosuch' (blocks: a) and no section of that name"), std::string::npos)
      << d[0].message;
}

TEST(BadInput, SetValueOutOfRangePointsAtTheCommandLine) {
  pneuma::LoadOptions o;
  o.sets = {"s.tau=-1"};
  const auto d = pneuma::testing::check_yaml(
      "tick: 1ms\nblocks:\n  w: {type: basic.sine}\n  s: {type: basic.lowpass, inputs: {u: w.y}}\n", o);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].loc.file, "<command line>");
  EXPECT_EQ(d[0].loc.col, 7);  // the value after "s.tau="
  EXPECT_NE(d[0].message.find("out of range"), std::string::npos) << d[0].message;
}

}  // namespace
