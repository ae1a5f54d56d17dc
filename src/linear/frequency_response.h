#ifndef ANTENNA_LINEAR_FREQUENCY_RESPONSE_H_
#define ANTENNA_LINEAR_FREQUENCY_RESPONSE_H_

// The frequency response G(jw) = C (jw I - A)^-1 B + D of a system of any
// size, by SLICOT's TB05AD (Laub 1986): A is reduced once to upper
// Hessenberg form H = Q^T A Q (B, C to Q^T B, C Q), then each frequency
// costs one Hessenberg solve, O(n^2) instead of the O(n^3) of a dense LU.
// This file's .cc and design/smoothed_abscissa.cc are the only code that
// calls SLICOT.

#include <complex>

#include <Eigen/Core>

#include "linear/state_space.h"

namespace antenna {

class FrequencyResponse {
 public:
  /// Throws std::invalid_argument for an invalid system.
  explicit FrequencyResponse(const StateSpaceSystem& system);
  /// G(j omega), outputs x inputs. Throws std::domain_error where j omega
  /// is (numerically) an eigenvalue of A (TB05AD's INFO = 2: the
  /// Hessenberg matrix jw I - H is singular to working precision).
  /// Thread safe (each call has its own workspace).
  Eigen::MatrixXcd At(double omega_rad_s) const;
  /// G(j omega)(0, 0): the response of a single-input single-output system.
  std::complex<double> Scalar(double omega_rad_s) const { return At(omega_rad_s)(0, 0); }
  int num_states() const { return static_cast<int>(h_.rows()); }

 private:
  Eigen::MatrixXd h_, b_, c_, d_;
};

}  // namespace antenna

#endif  // ANTENNA_LINEAR_FREQUENCY_RESPONSE_H_
