// The reproduction's measures of one run (issue 5), computed from logged signals sampled
// on every tick:
//   impact peak    largest F within `impact_window_s` (0.5 s) of the first contact
//                  (the first sample the plant reports contact)
//   steady error   RMS and max of |F − F_r| over the steady window: the samples where the
//                  plan demands contact (θ_p past the environment's angle θ_e, a window
//                  that does not depend on the controller), less the first
//                  `steady_skip_s` (1 s) of each such episode
//   settle time    from the first contact to the first instant after which |F − F_r| stays
//                  within `settle_band_n` (0.1 N) for `settle_hold_s` (0.5 s)
//   safety         whether the supervisor tripped at any sample, when, and why (force
//                  limit, angle limit, ...): after a trip on the wrist the muscles are
//                  exhausted, so the later force says nothing about the controller
// NaN marks "not measurable" (no contact, no steady window, never settled).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace pneuma::reproduce {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One run, one sample per tick (all vectors of the size of t).
struct Signals {
  std::vector<double> t;            ///< s
  std::vector<double> force;        ///< measured contact force F [N] (what the controller sees)
  std::vector<double> in_contact;   ///< the plant's contact flag, 0/1
  std::vector<double> plan_theta;   ///< planned angle of the contact axis θ_p [rad]
  std::vector<double> env_theta;    ///< angle of the environment's surface point θ_e [rad]
  std::vector<double> tripped;      ///< safety supervisor latched trip, 0/1 (empty: none)
  std::vector<double> trip_reason;  ///< its reason code (1 non-finite, 2 force, 3 angle, 4 stale)
  double force_ref = 0.0;           ///< F_r [N]
};

struct MetricOptions {
  double impact_window_s = 0.5;
  double steady_skip_s = 1.0;
  double steady_tail_s = 0.25;
  double settle_band_n = 0.1;
  double settle_hold_s = 0.5;
};

struct Metrics {
  double first_contact_s = kNaN;
  double impact_peak_n = kNaN;
  double max_force_n = kNaN;       ///< largest F of the whole run
  double steady_rms_n = kNaN;
  double steady_max_n = kNaN;
  double steady_s = 0.0;           ///< length of the steady window
  double settle_s = kNaN;          ///< from first contact
  bool safety_hit = false;
  double trip_s = kNaN;            ///< time of the trip
  int trip_reason = 0;             ///< reason code at the trip (0: unknown or none)
};

/// Demanded-contact flag per sample: θ_p > θ_e.
std::vector<bool> demanded_contact(const Signals& s);
/// The steady window: demanded contact less the first `skip_s` and the last `tail_s` of
/// each episode (an episode still open at the end of the run keeps its tail).
std::vector<bool> steady_window(const Signals& s, double skip_s, double tail_s);
Metrics compute_metrics(const Signals& s, const MetricOptions& o = {});

}  // namespace pneuma::reproduce
