#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

ScalarProfile minimumJerk(double s) {
  // Outside [0, 1] the profile is flat at 0 or 1: derivatives are exactly zero there, which is
  // what makes hold → spline → hold C².
  if (!(s > 0.0)) return {0.0, 0.0, 0.0};
  if (s >= 1.0) return {1.0, 0.0, 0.0};
  const double s2 = s * s;
  const double s3 = s2 * s;
  ScalarProfile p;
  p.value = s3 * (10.0 + s * (-15.0 + 6.0 * s));     // 10s³ − 15s⁴ + 6s⁵
  p.first = s2 * (30.0 + s * (-60.0 + 30.0 * s));    // 30s² − 60s³ + 30s⁴
  p.second = s * (60.0 + s * (-180.0 + 120.0 * s));  // 60s − 180s² + 120s³
  return p;
}

}  // namespace legik
