#ifndef ANTENNA_ANALYSIS_SETTLING_H_
#define ANTENNA_ANALYSIS_SETTLING_H_

// Measures of a sampled time response, below the jobs that report them
// (response, design verification, Monte Carlo members, slew, FE slew).

#include <optional>
#include <vector>

namespace antenna {

/// The 1 % settling time of a signal: the first output time after which
/// |y| < fraction * max|y| for good; -1 if the last sample is not below it.
double SettlingTime(const std::vector<double>& t, const std::vector<double>& y, double fraction);

/// The time to quiet: the first t_i after which |e| <= band for good; unset
/// if e's last sample is outside.
std::optional<double> TimeToQuiet(const std::vector<double>& t, const std::vector<double>& e, double band);

}  // namespace antenna

#endif  // ANTENNA_ANALYSIS_SETTLING_H_
