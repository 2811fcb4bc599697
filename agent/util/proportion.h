// Interval estimates for a share of successes (k of n): the Wilson score
// interval, which stays inside [0, 1] and behaves at k = 0 and k = n, where
// the normal approximation does not. Pure functions.
#ifndef GDA_AGENT_UTIL_PROPORTION_H_
#define GDA_AGENT_UTIL_PROPORTION_H_

#include <algorithm>
#include <cmath>
#include <utility>

namespace gda {

// The 95 % Wilson interval (z = 1.96) of k successes in n trials; {0, 0} when n is 0.
inline std::pair<double, double> WilsonInterval(int k, int n, double z = 1.959963984540054) {
  if (n <= 0) return {0.0, 0.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace gda

#endif  // GDA_AGENT_UTIL_PROPORTION_H_
