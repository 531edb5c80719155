#pragma once
// Discrete Fourier transform of any length, X_k = Σ_j x_j exp(−2πi jk/n), k = 0..n−1 (NumPy's
// numpy.fft.fft convention: no scaling forward, 1/n on the inverse).
// Powers of two: iterative radix-2 Cooley–Tukey (Cooley & Tukey 1965). Other lengths: Bluestein's
// chirp-z algorithm (Bluestein 1970), which writes the DFT as a convolution computed with radix-2
// transforms of length ≥ 2n−1, so every length costs O(n log n). Twiddle factors are evaluated
// directly (no recurrence) and the chirp phase k² is reduced modulo 2n in integers, so the error
// stays at a few ulps of the largest |X_k|.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"

namespace acto {

namespace detail {

/// a·b without the C99 Annex G NaN/inf recovery that makes std::complex's operator* a library call.
inline std::complex<double> complex_mul(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

/// Iterative radix-2 transform of one power-of-two length, twiddles computed once.
class Radix2Plan {
 public:
  explicit Radix2Plan(std::size_t n) : n_(n), twiddle_(n / 2) {
    for (std::size_t k = 0; k < n / 2; ++k)
      twiddle_[k] = std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k) /
                                        static_cast<double>(n));
  }
  /// In place, a.size() == n: forward (e^{−2πi jk/n}) or inverse (e^{+…}, unscaled).
  void transform(std::vector<std::complex<double>>& a, bool inverse) const {
    if (n_ < 2) return;
    for (std::size_t i = 1, j = 0; i < n_; ++i) {  // bit-reversal permutation
      std::size_t bit = n_ >> 1;
      for (; j & bit; bit >>= 1) j ^= bit;
      j ^= bit;
      if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n_; len <<= 1) {
      const std::size_t half = len / 2, stride = n_ / len;
      for (std::size_t start = 0; start < n_; start += len) {
        for (std::size_t j = 0; j < half; ++j) {
          const std::complex<double> w = inverse ? std::conj(twiddle_[j * stride]) : twiddle_[j * stride];
          const std::complex<double> u = a[start + j];
          const std::complex<double> v = complex_mul(a[start + j + half], w);
          a[start + j] = u + v;
          a[start + j + half] = u - v;
        }
      }
    }
  }

 private:
  std::size_t n_;
  std::vector<std::complex<double>> twiddle_;
};

/// Forward DFT of one length n ≥ 1, reusable: radix-2 for powers of two, else Bluestein over a
/// radix-2 length m ≥ 2n − 1 with the chirp and the chirp filter's spectrum computed once.
class FftPlan {
 public:
  explicit FftPlan(std::size_t n) : n_(n), m_(padded_length(n)), radix2_(m_) {
    if (n == 0) throw_parameter("fft length", n, ">= 1");
    if (m_ == n_) return;
    // chirp c_k = exp(−iπ k²/n), with k² reduced mod 2n exactly
    chirp_.resize(n);
    const std::uint64_t period = 2 * static_cast<std::uint64_t>(n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t k2 = (static_cast<std::uint64_t>(k) * k) % period;
      chirp_[k] = std::polar(1.0, -std::numbers::pi * static_cast<double>(k2) / static_cast<double>(n));
    }
    filter_.assign(m_, {});
    filter_[0] = std::conj(chirp_[0]);
    for (std::size_t k = 1; k < n; ++k) filter_[k] = filter_[m_ - k] = std::conj(chirp_[k]);
    radix2_.transform(filter_, false);
  }
  /// X_k = Σ_j x_j e^{−2πi jk/n} of x (size n).
  std::vector<std::complex<double>> forward(std::span<const std::complex<double>> x) const {
    if (m_ == n_) {
      std::vector<std::complex<double>> a(x.begin(), x.end());
      radix2_.transform(a, false);
      return a;
    }
    std::vector<std::complex<double>> a(m_);
    for (std::size_t k = 0; k < n_; ++k) a[k] = complex_mul(x[k], chirp_[k]);
    radix2_.transform(a, false);
    for (std::size_t k = 0; k < m_; ++k) a[k] = complex_mul(a[k], filter_[k]);
    radix2_.transform(a, true);
    const double scale = 1.0 / static_cast<double>(m_);
    std::vector<std::complex<double>> out(n_);
    for (std::size_t k = 0; k < n_; ++k) out[k] = complex_mul(a[k], chirp_[k]) * scale;
    return out;
  }
  /// Transform length n.
  std::size_t size() const { return n_; }

 private:
  static std::size_t padded_length(std::size_t n) {
    if (n == 0 || (n & (n - 1)) == 0) return n;
    std::size_t m = 1;
    while (m < 2 * n - 1) m <<= 1;
    return m;
  }
  std::size_t n_, m_;
  Radix2Plan radix2_;
  std::vector<std::complex<double>> chirp_, filter_;
};

}  // namespace detail

/// Forward DFT of x (any length ≥ 1), unscaled: X_k = Σ_j x_j exp(−2πi jk/n).
inline std::vector<std::complex<double>> fft(std::span<const std::complex<double>> x) {
  return detail::FftPlan(x.size()).forward(x);
}

/// Inverse DFT of X (any length ≥ 1), scaled by 1/n so that ifft(fft(x)) = x.
inline std::vector<std::complex<double>> ifft(std::span<const std::complex<double>> spectrum) {
  // ifft(X) = conj(fft(conj(X))) / n
  std::vector<std::complex<double>> conjugated(spectrum.size());
  for (std::size_t k = 0; k < spectrum.size(); ++k) conjugated[k] = std::conj(spectrum[k]);
  std::vector<std::complex<double>> out = fft(conjugated);
  const double scale = 1.0 / static_cast<double>(out.size());
  for (auto& v : out) v = std::conj(v) * scale;
  return out;
}

}  // namespace acto
