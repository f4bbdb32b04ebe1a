// The outputs: CSV columns and values, the JSON summary (nulls with notes for what is absent),
// and the gnuplot script, run through gnuplot when it is installed.
#include <gtest/gtest.h>

#include "graph_fixture.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "pneuma/analysis/freqresp/margins.hpp"
#include "pneuma/analysis/freqresp/multisine.hpp"
#include "pneuma/analysis/freqresp/report.hpp"
#include "runs.hpp"

namespace fr = pneuma::analysis;
using std::numbers::pi;

namespace {

const std::complex<double> j(0.0, 1.0);

fr::FrequencyResponse loop_like() {
  fr::FrequencyResponse r = fr::evaluate_on_grid(freqresp_test::log_frequencies(0.5, 50.0, 40), [](double f) {
    const double w = 2.0 * pi * f;
    return 40.0 * std::exp(-j * w * 0.0205) / (j * w);
  });
  r.coherence.assign(r.size(), 0.999);
  return r;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST(Report, CsvHasTheColumnsAndValues) {
  const fr::FrequencyResponse l = loop_like();
  const fr::FrequencyResponse model = fr::evaluate_on_grid(l.f_hz, [](double) { return std::complex<double>(0.5); });
  const fr::NamedResponse named[] = {{"L", &l}, {"model", &model}};
  std::istringstream csv(fr::bode_csv(named));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line,
            "f_hz,omega_rad_s,L_gain,L_gain_db,L_phase_deg,L_coherence,model_gain,model_gain_db,model_phase_deg,"
            "model_coherence");
  std::size_t rows = 0;
  double previous_phase = 0.0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> c = split(line);
    ASSERT_EQ(c.size(), 10u);
    const double f = std::stod(c[0]);
    EXPECT_NEAR(f, l.f_hz[rows], 1e-8 * f);
    EXPECT_NEAR(std::stod(c[1]), 2.0 * pi * f, 1e-7 * f);
    EXPECT_NEAR(std::stod(c[3]), 20.0 * std::log10(std::stod(c[2])), 1e-7);
    const double phase = std::stod(c[4]);
    EXPECT_NEAR(phase, -90.0 - 360.0 * f * 0.0205, 1e-6);  // unwrapped: reaches −459° at 50 Hz
    if (rows > 0) {
      EXPECT_LT(phase, previous_phase);
    }
    previous_phase = phase;
    EXPECT_EQ(c[9], "nan");
    ++rows;
  }
  EXPECT_EQ(rows, l.size());
  const fr::FrequencyResponse other = fr::evaluate_on_grid({1.0, 2.0}, [](double) { return std::complex<double>(1.0); });
  const fr::NamedResponse mismatched[] = {{"L", &l}, {"other", &other}};
  EXPECT_THROW(fr::bode_csv(mismatched), std::invalid_argument);
}

TEST(Report, JsonSummaryCarriesTheMarginsAndSaysWhatIsAbsent) {
  const fr::FrequencyResponse l = loop_like();
  fr::MultisineSpec spec;
  spec.f_min_hz = 0.5;
  spec.f_max_hz = 50.0;
  spec.lines = 40;
  spec.period_samples = 4096;
  spec.amplitude = 0.8;
  fr::Summary s;
  s.title = "test";
  s.excitation = fr::Multisine(spec, 1e-3).summary();
  s.margins = fr::loop_margins(l);
  const fr::FrequencyResponse flat = fr::evaluate_on_grid(l.f_hz, [](double) { return std::complex<double>(1.0); });
  s.bandwidth = fr::bandwidth_3db(flat);
  const nlohmann::json j = nlohmann::json::parse(fr::summary_json(s));
  EXPECT_EQ(j["excitation"]["kind"], "multisine");
  EXPECT_DOUBLE_EQ(j["amplitude"].get<double>(), 0.8);
  EXPECT_EQ(j["excitation"]["amplitude_definition"], "peak of the sampled signal");
  EXPECT_DOUBLE_EQ(j["band_hz"][0].get<double>(), s.excitation.f_min_hz);
  const auto& loop = j["loop_gain"];
  EXPECT_NEAR(loop["crossover_rad_s"].get<double>(), 40.0, 1e-6);
  EXPECT_NEAR(loop["crossover_hz"].get<double>(), 40.0 / (2.0 * pi), 1e-6);
  // Phase linear in f, interpolated linearly in ln f over steps δ = ln 1.125: error ≈ ωτ δ²/8 = 0.08°.
  EXPECT_NEAR(loop["phase_margin_deg"].get<double>(), 90.0 - 40.0 * 0.0205 * 180.0 / pi, 0.1);
  EXPECT_NEAR(loop["phase_margin_deg"].get<double>(), s.margins->phase_margin->phase_margin_deg, 1e-12);
  EXPECT_NEAR(loop["gain_margin_db"].get<double>(), s.margins->gain_margin->gain_margin_db, 1e-12);
  EXPECT_FALSE(loop.contains("phase_margin_note"));
  EXPECT_TRUE(j["closed_loop"]["bandwidth_hz"].is_null());
  EXPECT_NE(j["closed_loop"]["bandwidth_note"].get<std::string>().find("no −3 dB point"), std::string::npos);

  fr::Summary none;
  none.margins = fr::loop_margins(fr::restrict_band(l, 10.0, 50.0));  // |L| < 1 throughout
  const nlohmann::json k = nlohmann::json::parse(fr::summary_json(none));
  EXPECT_TRUE(k["loop_gain"]["crossover_hz"].is_null());
  EXPECT_TRUE(k["loop_gain"]["phase_margin_deg"].is_null());
  EXPECT_NE(k["loop_gain"]["phase_margin_note"].get<std::string>().find("below 1"), std::string::npos);
}

TEST(Report, GnuplotScriptDrawsThreePanelsOnALogAxis) {
  const fr::FrequencyResponse l = loop_like();
  const fr::FrequencyResponse model = fr::evaluate_on_grid(l.f_hz, [](double f) {
    const double w = 2.0 * pi * f;
    return 40.0 * std::exp(-j * w * 0.0205) / (j * w);
  });
  const fr::NamedResponse named[] = {{"L", &l}, {"L_model", &model}};
  const std::filesystem::path dir = pneuma::testing::scratch_dir("freqresp_report");
  std::filesystem::create_directories(dir);
  fr::write_bode_csv(dir / "bode.csv", named);
  fr::write_gnuplot_script(dir / "bode.gp", dir / "bode.csv", dir / "bode.png", named);
  std::ifstream in(dir / "bode.gp");
  const std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* part : {"set logscale x", "set multiplot layout 3,1", "using 1:4 ", "using 1:5 ", "using 1:6 ",
                           "using 1:8 ", "using 1:9 ", "'gain [dB]'", "'phase [deg]'", "coherence"}) {
    EXPECT_NE(script.find(part), std::string::npos) << part;
  }
  EXPECT_EQ(script.find("using 1:10 "), std::string::npos);  // a model has no coherence to draw
  // the page title is taken literally: a graph's file name has '_', enhanced text's subscript
  const auto title = script.find("set multiplot layout 3,1 title ");
  ASSERT_NE(title, std::string::npos);
  EXPECT_NE(script.substr(title, script.find('\n', title) - title).find(" noenhanced"), std::string::npos);
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot not installed";
  std::filesystem::remove(dir / "bode.png");
  ASSERT_EQ(std::system(("gnuplot '" + (dir / "bode.gp").string() + "'").c_str()), 0);
  std::ifstream png(dir / "bode.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(dir / "bode.png"), 10000u);
}
