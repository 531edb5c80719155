#pragma once
// Power spectral density of a real, evenly sampled signal by Welch's method (Welch 1967, IEEE
// Trans. Audio Electroacoust. 15, 70): split into segments of nperseg samples overlapping by
// noverlap, detrend each, multiply by a window w, transform (acto/stats/fft.hpp, zero-padded to
// nfft), and average the periodograms
//   P(f_k) = c |Σ_j w_j x_j e^{−2πi jk/nfft}|² / (fs Σ_j w_j²)   (scaling density, unit²/Hz)
//   P(f_k) = c |…|² / (Σ_j w_j)²                                  (scaling spectrum, unit²)
// at f_k = k fs / nfft, k = 0..⌊nfft/2⌋, with c = 2 for the one-sided spectrum except at 0 and, for
// even nfft, at the Nyquist frequency (c = 1). Defaults are scipy.signal.welch's: periodic Hann
// window, nperseg = 256 or the signal length if shorter, noverlap = nperseg/2 (floor),
// nfft = nperseg, detrend = constant (subtract each segment's mean), density scaling, mean of the
// segments; segments that do not fit whole at the end are dropped. With density scaling
// Σ_k P(f_k) · fs/nfft approximates the signal's variance (Parseval).
// Unlike SciPy, which warns and shrinks it, an explicit nperseg longer than the signal throws.
#include <cmath>
#include <complex>
#include <cstddef>
#include <numbers>
#include <optional>
#include <span>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/stats/fft.hpp"
#include "acto/stats/input.hpp"

namespace acto {

/// Window applied to each Welch segment.
enum class SpectralWindow {
  hann,   ///< periodic Hann, w_j = 0.5 − 0.5 cos(2πj/N) (scipy's get_window('hann', N))
  boxcar  ///< w_j = 1 (rectangular)
};

/// Trend removed from each Welch segment before windowing.
enum class Detrend {
  none,      ///< keep the segment as it is
  constant,  ///< subtract the segment's mean
  linear     ///< subtract the segment's least-squares straight line
};

/// Normalisation of a Welch spectrum.
enum class SpectralScaling {
  density,  ///< power spectral density, unit²/Hz
  spectrum  ///< power spectrum, unit²
};

/// Options of welch(); the defaults are scipy.signal.welch's.
struct WelchOptions {
  double fs = 1.0;                      ///< sampling frequency, Hz (1/time unit), > 0
  std::size_t nperseg = 0;              ///< segment length; 0: 256, or the signal length if shorter
  std::optional<std::size_t> noverlap{};  ///< samples shared by neighbouring segments; nperseg/2
  std::size_t nfft = 0;                 ///< FFT length ≥ nperseg (zero padding); 0: nperseg
  SpectralWindow window = SpectralWindow::hann;  ///< window of each segment
  Detrend detrend = Detrend::constant;           ///< trend removed from each segment
  SpectralScaling scaling = SpectralScaling::density;  ///< density (unit²/Hz) or spectrum (unit²)
};

/// A one-sided spectrum: frequencies (Hz) and power at each (unit²/Hz or unit²).
struct Spectrum {
  std::vector<double> frequencies;  ///< f_k = k fs / nfft, Hz
  std::vector<double> power;        ///< P(f_k), unit²/Hz (density) or unit² (spectrum)
};

namespace detail {
/// Window of length n.
inline std::vector<double> spectral_window(SpectralWindow kind, std::size_t n) {
  std::vector<double> w(n, 1.0);
  if (kind == SpectralWindow::hann && n > 1) {  // SciPy's window of length 1 is [1]
    // periodic Hann as SciPy builds it: 0.5 + 0.5 cos(−π + 2πj/n)
    const double step = 2.0 * std::numbers::pi / static_cast<double>(n);
    for (std::size_t j = 0; j < n; ++j)
      w[j] = 0.5 + 0.5 * std::cos(-std::numbers::pi + static_cast<double>(j) * step);
  }
  return w;
}

/// Removes the trend of one segment in place.
inline void detrend_segment(std::span<double> x, Detrend kind) {
  if (kind == Detrend::none) return;
  const double n = static_cast<double>(x.size());
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= n;
  if (kind == Detrend::constant) {
    for (double& v : x) v -= mean;
    return;
  }
  // least-squares line about the centre t = j − (n−1)/2
  const double centre = 0.5 * (n - 1.0);
  double stt = 0.0, stx = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double t = static_cast<double>(j) - centre;
    stt += t * t;
    stx += t * (x[j] - mean);
  }
  const double slope = stt > 0 ? stx / stt : 0.0;
  for (std::size_t j = 0; j < x.size(); ++j)
    x[j] -= mean + slope * (static_cast<double>(j) - centre);
}
}  // namespace detail

/// Welch power spectral density of a real signal (≥ 1 finite samples), one-sided.
inline Spectrum welch(std::span<const double> signal, const WelchOptions& options = {}) {
  detail::require_sample("signal", signal, 1);
  require_positive("fs", options.fs);
  const std::size_t n = signal.size();
  std::size_t nperseg = options.nperseg;
  if (nperseg == 0) {
    nperseg = n < 256 ? n : 256;
  } else if (nperseg > n) {
    throw_parameter("nperseg", nperseg, "<= the signal length " + detail::to_text(n));
  }
  const std::size_t noverlap = options.noverlap.value_or(nperseg / 2);
  if (noverlap >= nperseg)
    throw_parameter("noverlap", noverlap, "< nperseg = " + detail::to_text(nperseg));
  const std::size_t nfft = options.nfft == 0 ? nperseg : options.nfft;
  if (nfft < nperseg) throw_parameter("nfft", nfft, ">= nperseg = " + detail::to_text(nperseg));

  const std::vector<double> w = detail::spectral_window(options.window, nperseg);
  double sum_w = 0.0, sum_w2 = 0.0;
  for (double v : w) {
    sum_w += v;
    sum_w2 += v * v;
  }
  const double scale = options.scaling == SpectralScaling::density ? 1.0 / (options.fs * sum_w2)
                                                                   : 1.0 / (sum_w * sum_w);
  const std::size_t step = nperseg - noverlap;
  const std::size_t segments = (n - noverlap) / step;
  const std::size_t bins = nfft / 2 + 1;

  Spectrum out;
  out.power.assign(bins, 0.0);
  std::vector<double> segment(nperseg);
  std::vector<std::complex<double>> buffer(nfft);
  const detail::FftPlan plan(nfft);
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t start = s * step;
    for (std::size_t j = 0; j < nperseg; ++j) segment[j] = signal[start + j];
    detail::detrend_segment(segment, options.detrend);
    for (std::size_t j = 0; j < nfft; ++j) buffer[j] = j < nperseg ? segment[j] * w[j] : 0.0;
    const std::vector<std::complex<double>> spectrum = plan.forward(buffer);
    for (std::size_t k = 0; k < bins; ++k) out.power[k] += std::norm(spectrum[k]);
  }
  const std::size_t last_doubled = nfft % 2 ? bins : bins - 1;  // Nyquist bin only for even nfft
  for (std::size_t k = 0; k < bins; ++k) {
    const double one_sided = (k > 0 && k < last_doubled) ? 2.0 : 1.0;
    out.power[k] *= one_sided * scale / static_cast<double>(segments);
  }
  // as numpy.fft.rfftfreq: k × 1/(nfft/fs)
  const double df = 1.0 / (static_cast<double>(nfft) * (1.0 / options.fs));
  out.frequencies.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) out.frequencies[k] = static_cast<double>(k) * df;
  return out;
}

}  // namespace acto
