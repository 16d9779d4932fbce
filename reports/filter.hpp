// Zero-phase low-pass filter of a sampled series for drawing a trend over a noisy band (base shear).
#pragma once
#include <vector>

namespace mdem::reports {

// A Gaussian-weighted centred moving average (GSL gsl_filter_gaussian, window ±4σ, ends padded
// with the end values). Centred, so it shifts nothing in time (zero phase). Its gain at frequency
// f is that of the Gaussian kernel, exp(−2π²σ²f²) (the sampled kernel's aliasing is below 1e-6
// once σ is a sample or more, its truncation at ±4σ below 1e-3). The cut-off f_c is where the
// gain is 1/√2 (−3 dB): σ = √(ln 2)/(2π f_c).
double lowpass_sigma(double cutoff_hz);              // s
double lowpass_gain(double cutoff_hz, double f_hz);  // exp(−2π²σ²f²)
// The filtered series; empty when σ is under one sample (dt ≥ σ: nothing the filter would
// remove is resolved) or the series is shorter than 3 samples.
std::vector<double> lowpass(const std::vector<double>& x, double dt, double cutoff_hz);

}  // namespace mdem::reports
