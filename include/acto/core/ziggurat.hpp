#pragma once
// The ziggurat of the standard normal density f(x) = exp(−x²/2) in 128 strips of equal area
// (Marsaglia & Tsang, J. Stat. Softw. 5(8), 2000), in Doornik's form where a draw's strip and
// its abscissa come from separate bits (Doornik, "An improved ziggurat method to generate
// normal random samples", 2005): 99% of deviates cost one 64-bit draw and one comparison.
#include <array>
#include <cmath>
#include <cstddef>

namespace acto::detail {

class NormalZiggurat {
 public:
  static constexpr int strips = 128;
  static constexpr double tail_start = 3.442619855899;       // R: where the base strip's tail begins
  static constexpr double strip_area = 9.91256303526217e-3;  // V: the area of every strip

  /// The table, built once (thread-safe static initialisation).
  static const NormalZiggurat& table() {
    static const NormalZiggurat t;
    return t;
  }
  /// Strip i's half-width: x(0) = V / f(R) (the base strip, tail included), x(1) = R, …, x(128) = 0.
  double x(int i) const { return x_[static_cast<std::size_t>(i)]; }
  /// x(i + 1) / x(i): the share of strip i that lies wholly under the curve.
  double core(int i) const { return core_[static_cast<std::size_t>(i)]; }

 private:
  NormalZiggurat() {
    const auto f = [](double v) { return std::exp(-0.5 * v * v); };
    x_[0] = strip_area / f(tail_start);
    x_[1] = tail_start;
    // Strip i spans f(x_i) ≤ y ≤ f(x_{i+1}) over |x| ≤ x_i: x_i (f(x_{i+1}) − f(x_i)) = V.
    for (int i = 1; i + 1 < strips; ++i) x_[i + 1] = std::sqrt(-2 * std::log(strip_area / x_[i] + f(x_[i])));
    x_[strips] = 0;
    for (int i = 0; i < strips; ++i) core_[i] = x_[i + 1] / x_[i];
  }
  std::array<double, strips + 1> x_{};
  std::array<double, strips> core_{};
};

}  // namespace acto::detail
