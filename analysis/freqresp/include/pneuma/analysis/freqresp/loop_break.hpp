// Loop measurement by injection at a summing point (loop breaking), and closed-loop transfer
// from a reference injection.
//
// Sign convention (negative feedback). At the summing point v = e + d: d is the injection, e
// the signal arriving from the loop, v the signal going on into the loop. Going once round the
// loop from v back to e gives e = −L v, so L is the usual open-loop gain: L = C P for a
// controller C and plant P in a negative-feedback loop (for a simple open-loop-stable L,
// integrators allowed, positive margins mean a stable closed loop). Then, with spectra referred to d
// (d is uncorrelated with the loop's noise, so noise injected anywhere else averages out):
//   L = −S_de / S_dv,   S = 1/(1 + L) = S_dv / S_dd,   T = L/(1 + L) = −S_de / S_dd = 1 − S.
// The spectrum of d cancels in L: d serves only as the instrument, uncorrelated with the noise.
#pragma once

#include <span>

#include "pneuma/analysis/freqresp/frequency_response.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"
#include "pneuma/analysis/freqresp/stepped_sine.hpp"
#include "pneuma/analysis/freqresp/welch.hpp"

namespace pneuma::analysis {

struct LoopBreakEstimate {
  FrequencyResponse loop_gain;      ///< L; coherence min(γ²_de, γ²_dv)
  FrequencyResponse sensitivity;    ///< S; coherence γ²_dv
  FrequencyResponse complementary;  ///< T; coherence γ²_de
};

/// From Welch cross spectra (any excitation d). Variances are not estimated.
LoopBreakEstimate loop_break_welch(std::span<const double> d, std::span<const double> e,
                                   std::span<const double> v, double sample_period_s,
                                   const WelchOptions& options);

/// From a periodic d (multisine, repeated chirp): L = −Ē/V̄, S = V̄/D̄, T = −Ē/D̄ at each line,
/// with the ratio-of-means variances of periodic.hpp.
LoopBreakEstimate loop_break_periodic(std::span<const double> d, std::span<const double> e,
                                      std::span<const double> v, const PeriodicLayout& layout,
                                      double sample_period_s);

/// From stepped sines: the single-bin coefficients of e and v at each step.
LoopBreakEstimate loop_break_stepped(const SteppedSine& excitation, std::span<const double> d,
                                     std::span<const double> e, std::span<const double> v);

/// Transfer from signal a to signal b with d as instrument: G_ab = S_db / S_da. Consistent when
/// the noise on a and b is uncorrelated with d, even inside a loop. Coherence min(γ²_da, γ²_db).
FrequencyResponse instrumented_transfer_welch(std::span<const double> d, std::span<const double> a,
                                              std::span<const double> b, double sample_period_s,
                                              const WelchOptions& options);
/// The same with a periodic d: B̄/Ā per line.
FrequencyResponse instrumented_transfer_periodic(std::span<const double> d, std::span<const double> a,
                                                 std::span<const double> b, const PeriodicLayout& layout,
                                                 double sample_period_s);

/// Two estimates of the closed-loop transfer F/F_r from an injection r into the reference path:
/// F_r is the reference the loop receives (r itself, or r shaped or measured), F the output.
struct ClosedLoopEstimates {
  FrequencyResponse h1;            ///< S_{F_r F}/S_{F_r F_r}: biased low by noise on F_r
  FrequencyResponse instrumented;  ///< S_{r F}/S_{r F_r}: the spectrum of r cancels
};
ClosedLoopEstimates closed_loop_welch(std::span<const double> r, std::span<const double> f_ref,
                                      std::span<const double> f, double sample_period_s,
                                      const WelchOptions& options);
ClosedLoopEstimates closed_loop_periodic(std::span<const double> r, std::span<const double> f_ref,
                                         std::span<const double> f, const PeriodicLayout& layout,
                                         double sample_period_s);

/// T = L/(1 + L) and S = 1/(1 + L) from a measured loop gain (unity feedback, reference entering
/// at the error summing point); coherence and variance carried over from L (variance scaled by
/// |dT/dL|² = |S|⁴, resp. |dS/dL|² = |S|⁴).
FrequencyResponse complementary_from_loop_gain(const FrequencyResponse& loop_gain);
FrequencyResponse sensitivity_from_loop_gain(const FrequencyResponse& loop_gain);

}  // namespace pneuma::analysis
