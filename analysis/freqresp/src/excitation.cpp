#include "pneuma/analysis/freqresp/excitation.hpp"

namespace pneuma::analysis {

double excitation_value(const Excitation& excitation, std::int64_t n) noexcept {
  return std::visit([n](const auto& x) { return x.value(n); }, excitation);
}

std::size_t excitation_samples(const Excitation& excitation) {
  return std::visit([](const auto& x) { return x.total_samples(); }, excitation);
}

ExcitationSummary describe(const Excitation& excitation) {
  return std::visit([](const auto& x) { return x.summary(); }, excitation);
}

}  // namespace pneuma::analysis
