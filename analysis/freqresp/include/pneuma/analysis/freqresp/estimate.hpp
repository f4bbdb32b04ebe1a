// All estimators: Welch H1 (welch.hpp), periodic line averaging (periodic.hpp), stepped-sine
// correlation (sine_correlation.hpp), loop breaking and closed-loop transfer (loop_break.hpp).
#pragma once

#include "pneuma/analysis/freqresp/loop_break.hpp"
#include "pneuma/analysis/freqresp/periodic.hpp"
#include "pneuma/analysis/freqresp/sine_correlation.hpp"
#include "pneuma/analysis/freqresp/welch.hpp"
