// The excitations of a frequency response as blocks: y is sample n − start/tick of the
// generator (0 before and after the record). The generator is built at configure (its
// tables allocated there); step() reads one sample. The parameters are those of the
// generators' specs (pneuma/analysis/freqresp), in the graph's units.
#include <cmath>
#include <stdexcept>
#include <string>

#include "pneuma/analysis/freqresp/excitation.hpp"
#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::excitation {

namespace {

using analysis::Excitation;

/// Common to the three: when the record starts, its output, one sample per block period.
class ExcitationBlock : public Block {
 public:
  void step(const Tick& tk) override {
    y_ = excitation_ ? analysis::excitation_value(*excitation_, tk.n / period_ - start_) : 0.0;
  }

 protected:
  /// Reads `start` and declares y; then `build` makes the generator (its errors become the
  /// block's configure error).
  template <class Build>
  void setup(Config& c, Build build) {
    const double start = c.real("start", {.def = 0.0, .unit = "s", .min = 0.0,
                                          .doc = "when the record starts (the loop settles before)"});
    period_ = c.period_ticks();
    const double T = c.period_s();
    start_ = static_cast<std::int64_t>(std::llround(start / T));
    c.output("y", y_, {.doc = "the excitation (0 before start and after the record)", .depends_on = from_state});
    if (c.describing()) return;
    try {
      excitation_.emplace(build(T));
    } catch (const std::invalid_argument& e) {
      c.error(e.what());
    }
  }

 private:
  std::optional<Excitation> excitation_;
  std::int64_t start_ = 0, period_ = 1;
  Output<double> y_;
};

std::size_t count(Config& c, const char* name, std::int64_t def, std::int64_t min, const char* doc) {
  return static_cast<std::size_t>(c.integer(name, {.def = def, .min = min, .doc = doc}));
}

class MultisineBlock final : public ExcitationBlock {
 public:
  void configure(Config& c) override {
    analysis::MultisineSpec s;
    s.f_min_hz = c.real("f_min", {.unit = "Hz", .above = 0.0, .doc = "lowest line (snapped to a bin of the period)"});
    s.f_max_hz = c.real("f_max", {.unit = "Hz", .above = 0.0, .doc = "highest line, below Nyquist"});
    s.lines = count(c, "lines", 40, 1, "log-spaced lines asked for (lines sharing a bin merge)");
    s.period_samples = count(c, "period_samples", 8192, 4, "samples per period N (a power of 2 is fastest)");
    s.amplitude = c.real("amplitude", {.above = 0.0, .doc = "peak (or RMS) of the sampled signal, in the injected input's unit"});
    s.amplitude_measure = c.choice("amplitude_measure", {.def = "peak", .choices = {"peak", "rms"},
                                                         .doc = "what amplitude is"}) == "rms"
                              ? analysis::AmplitudeMeasure::rms
                              : analysis::AmplitudeMeasure::peak;
    s.phases = c.choice("phases", {.def = "schroeder", .choices = {"schroeder", "random"}, .doc = "initial phases"}) ==
                       "random"
                   ? analysis::MultisinePhases::random
                   : analysis::MultisinePhases::schroeder;
    s.seed = static_cast<std::uint64_t>(c.integer("seed", {.def = 1, .min = 0, .doc = "random phases' seed"}));
    s.periods = count(c, "periods", 8, 2, "measured periods");
    s.settle_periods = count(c, "settle_periods", 1, 0, "periods played first and discarded");
    s.crest_iterations = count(c, "crest_iterations", 100, 0, "crest-factor reduction by clipping, iterations");
    setup(c, [&](double T) { return Excitation(analysis::Multisine(s, T)); });
  }
};

class LogChirpBlock final : public ExcitationBlock {
 public:
  void configure(Config& c) override {
    analysis::LogChirpSpec s;
    s.f_min_hz = c.real("f_min", {.unit = "Hz", .above = 0.0, .doc = "start frequency"});
    s.f_max_hz = c.real("f_max", {.unit = "Hz", .above = 0.0, .doc = "end frequency, below Nyquist"});
    s.duration_s = c.real("duration", {.unit = "s", .above = 0.0, .doc = "sweep time (snapped to whole cycles)"});
    s.amplitude = c.real("amplitude", {.above = 0.0, .doc = "peak, in the injected input's unit"});
    s.rest_s = c.real("rest", {.def = 0.0, .unit = "s", .min = 0.0, .doc = "silence after each sweep"});
    s.repeats = count(c, "repeats", 2, 1, "sweeps in the record, settle included");
    s.settle_blocks = count(c, "settle_blocks", 1, 0, "sweeps the estimator discards");
    setup(c, [&](double T) { return Excitation(analysis::LogChirp(s, T)); });
  }
};

class SteppedSineBlock final : public ExcitationBlock {
 public:
  void configure(Config& c) override {
    analysis::SteppedSineSpec s;
    s.f_hz = c.reals("frequencies", {.unit = "Hz", .above = 0.0, .doc = "one step per frequency (snapped to whole cycles)"});
    s.amplitude = c.real("amplitude", {.above = 0.0, .doc = "peak of each sine, in the injected input's unit"});
    s.settle_s = c.real("settle", {.def = 1.0, .unit = "s", .min = 0.0, .doc = "held before measuring, at every step"});
    s.cycles = count(c, "cycles", 10, 1, "measured cycles per step");
    setup(c, [&](double T) { return Excitation(analysis::SteppedSine(s, T)); });
  }
};

}  // namespace

}  // namespace pneuma::excitation

PNEUMA_PLUGIN("excitation", "1.0.0") {
  using namespace pneuma::excitation;
  registry.add<MultisineBlock>("multisine", "periodic multisine on DFT bins, for an averaged frequency response");
  registry.add<LogChirpBlock>("log_chirp", "logarithmic sweep f_min → f_max, repeated, for a frequency response");
  registry.add<SteppedSineBlock>("stepped_sine", "one sine after another, whole cycles each, for a frequency response");
}
