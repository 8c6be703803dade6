// The COG trajectory whose zero-moment point follows a given reference exactly, on the
// cart-table model (Kajita et al., ICRA 2003): a COG at constant height z_c has the ZMP
//   p = c − (z_c / g) c̈     (per horizontal axis),
// so c̈ = ω² (c − p) with ω² = g / z_c. Of its solutions, the one bounded in both time
// directions is the two-sided exponential smoothing of the reference,
//   c(t) = (ω/2) ∫ e^{−ω|t−s|} p(s) ds = (F(t) + B(t)) / 2,
//   F(t) = ω ∫_{−∞}^t e^{−ω(t−s)} p(s) ds  (causal),   B(t) = ω ∫_t^{∞} e^{−ω(s−t)} p(s) ds,
// with ċ = ω (B − F) / 2. It is what Kajita's preview controller converges to as its preview
// horizon grows: the COG starts moving before the ZMP does, by about 1/ω (0.12 s for
// LittleDog's z_c ≈ 0.14 m).
//
// The reference is given as samples p_k = p(t_0 + k h), k = 0..N, linear in between, constant before
// the first and after the last; F and B are then computed exactly by one forward and one
// backward recursion.
//
// A re-plan that changes the reference only from sample a on need not redo the whole walk:
// F up to a is unchanged, and B(t) forgets the reference beyond t + H by e^{−ωH}. solveWindow
// recomputes samples a..b only, holding the reference constant after b; at t ≤ t_b − H it
// differs from the full solve by at most e^{−ωH} max|p − p_b| (tested), and later than t_b
// it is the solution for that held reference.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <span>
#include <vector>

#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

inline constexpr double kCartTableGravity = 9.81;  // m/s², the cart-table model's g

class ZmpPreview {
 public:
  ZmpPreview() = default;
  // `height`: z_c (m, > 0); samples at t = start_time, start_time + step, ... up to past
  // `end_time` (≥ start_time). Allocates here only.
  ZmpPreview(double height, double start_time, double end_time, double step);

  double omega() const { return omega_; }
  double step() const { return step_; }
  int sampleCount() const { return static_cast<int>(f_.size()); }
  double sampleTime(int k) const { return start_ + k * step_; }

  // Recomputes c from the reference samples (size sampleCount()). Allocation-free, O(N).
  void solve(std::span<const Eigen::Vector2d> reference);
  // Recomputes samples [first, last] from reference[first..last] (the others are not read),
  // keeping F at `first` and holding the reference at its sample `last` from then on (the
  // samples after it are no longer used). `first` is clamped to lastSolved(), `last` to
  // [first, sampleCount() − 1]. Allocation-free, O(last − first).
  void solveWindow(std::span<const Eigen::Vector2d> reference, int first, int last);
  // The last sample the solution uses: sampleCount() − 1 after solve(), `last` after solveWindow.
  int lastSolved() const { return last_; }
  // The sample at or before t (clamped to [0, sampleCount() − 1]).
  int sampleAtOrBefore(double t) const;

  // c, ċ, c̈ = ω² (c − p) at any t (the reference is constant outside the samples), exact for
  // the piecewise-linear reference: c is C² and its ZMP is that reference. Allocation-free.
  SplinePoint2d evaluate(double t) const;
  // The sampled reference, linear between samples.
  Eigen::Vector2d reference(double t) const;

 private:
  double omega_ = 0.0, start_ = 0.0, step_ = 0.0;
  int last_ = -1;
  std::vector<Eigen::Vector2d> p_, f_, b_;  // reference, F and B at the samples
};

}  // namespace legik
