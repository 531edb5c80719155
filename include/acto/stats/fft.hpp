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

/// In-place radix-2 transform; a.size() must be a power of two. sign = −1 forward, +1 inverse
/// (unscaled).
inline void fft_radix2(std::vector<std::complex<double>>& a, int sign) {
  const std::size_t n = a.size();
  if (n < 2) return;
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversal permutation
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  std::vector<std::complex<double>> twiddle(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k)
    twiddle[k] = std::polar(1.0, sign * 2.0 * std::numbers::pi * static_cast<double>(k) /
                                     static_cast<double>(n));
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, stride = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t j = 0; j < half; ++j) {
        const std::complex<double> u = a[start + j];
        const std::complex<double> v = a[start + j + half] * twiddle[j * stride];
        a[start + j] = u + v;
        a[start + j + half] = u - v;
      }
    }
  }
}

/// Bluestein's chirp-z forward transform of any length.
inline std::vector<std::complex<double>> fft_bluestein(std::span<const std::complex<double>> x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  // chirp c_k = exp(−iπ k²/n), with k² reduced mod 2n exactly
  std::vector<std::complex<double>> chirp(n);
  const std::uint64_t period = 2 * static_cast<std::uint64_t>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t k2 = (static_cast<std::uint64_t>(k) * k) % period;
    chirp[k] = std::polar(1.0, -std::numbers::pi * static_cast<double>(k2) / static_cast<double>(n));
  }
  std::vector<std::complex<double>> a(m), b(m);
  for (std::size_t k = 0; k < n; ++k) a[k] = x[k] * chirp[k];
  b[0] = std::conj(chirp[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(chirp[k]);
  fft_radix2(a, -1);
  fft_radix2(b, -1);
  for (std::size_t k = 0; k < m; ++k) a[k] *= b[k];
  fft_radix2(a, +1);
  std::vector<std::complex<double>> out(n);
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) out[k] = a[k] * scale * chirp[k];
  return out;
}

}  // namespace detail

/// Forward DFT of x (any length ≥ 1), unscaled: X_k = Σ_j x_j exp(−2πi jk/n).
inline std::vector<std::complex<double>> fft(std::span<const std::complex<double>> x) {
  const std::size_t n = x.size();
  if (n == 0) throw_parameter("fft length", n, ">= 1");
  if ((n & (n - 1)) == 0) {
    std::vector<std::complex<double>> a(x.begin(), x.end());
    detail::fft_radix2(a, -1);
    return a;
  }
  return detail::fft_bluestein(x);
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
