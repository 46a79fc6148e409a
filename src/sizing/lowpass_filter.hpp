#pragma once
// Zero-phase low-pass filtering of sampled signals (2nd-order Butterworth run
// forward and backward, like MATLAB/SciPy filtfilt), and resampling of
// irregularly timed samples onto a uniform grid.
#include <vector>

namespace momav::sizing {

// Zero-phase 2nd-order Butterworth low-pass (forward-backward: 4th-order
// magnitude, -6 dB at cutoff_hz, no delay). Edges are padded by odd
// reflection and the filter starts in steady state, so a constant or a ramp
// passes unchanged. Requires 0 < cutoff_hz < sample_rate_hz / 2.
std::vector<double> lowpass_zero_phase(const std::vector<double>& x, double sample_rate_hz, double cutoff_hz);

// Linear interpolation of (t, x) at t0, t0 + 1/rate, ... up to t1. Samples
// with equal times are averaged first. t must be non-decreasing.
std::vector<double> resample_uniform(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1,
                                     double rate_hz);

}  // namespace momav::sizing
