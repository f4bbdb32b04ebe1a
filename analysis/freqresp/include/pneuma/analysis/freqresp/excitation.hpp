// Any of the three excitations behind one value(n) call, for the framework's tick loop.
#pragma once

#include <cstdint>
#include <variant>

#include "pneuma/analysis/freqresp/excitation_summary.hpp"
#include "pneuma/analysis/freqresp/log_chirp.hpp"
#include "pneuma/analysis/freqresp/multisine.hpp"
#include "pneuma/analysis/freqresp/stepped_sine.hpp"

namespace pneuma::analysis {

using Excitation = std::variant<Multisine, LogChirp, SteppedSine>;

/// Sample n of the excitation (no allocation).
double excitation_value(const Excitation& excitation, std::int64_t n) noexcept;
std::size_t excitation_samples(const Excitation& excitation);
ExcitationSummary describe(const Excitation& excitation);

}  // namespace pneuma::analysis
