#pragma once
// cos θ and sin θ of a particle's rotation. Rotations of bonded particles are
// small, and the library calls cost more than a whole closed-form bond
// update, so for |θ| < 1/8 the Taylor series are summed to θ^12 and θ^13
// (Horner form): the first omitted terms are below θ^14/14! < 1e-22, far
// under one ulp of the result. Deterministic: the same θ always gives the same
// bits, also when two angles are evaluated together (cos_sin_series with a
// vector type T: the same operations per lane). NaN takes the library path.
#include <cmath>

namespace dem {

inline constexpr double kRotationSeriesLimit = 0.125;

template <class T>
inline void cos_sin_series(T t, T& c, T& s) {
  const T t2 = t * t;
  c = 1.0 + t2 * (-1.0 / 2 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320 + t2 * (-1.0 / 3628800 +
                                                                                   t2 * (1.0 / 479001600))))));
  s = t * (1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880 + t2 * (-1.0 / 39916800 +
                                                                                   t2 * (1.0 / 6227020800.0)))))));
}

inline void cos_sin(double t, double& c, double& s) {
  if (!(std::abs(t) < kRotationSeriesLimit)) {
    c = std::cos(t);
    s = std::sin(t);
    return;
  }
  cos_sin_series(t, c, s);
}

} // namespace dem
