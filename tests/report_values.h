#ifndef ANTENNA_TESTS_REPORT_VALUES_H_
#define ANTENNA_TESTS_REPORT_VALUES_H_

// Numbers printed in the report that several tests start from.

#include <Eigen/Core>

#include "sim/integrator.h"

namespace antenna::testing_values {

/// The gain vector of section 5.5, report units.
inline Eigen::Matrix<double, 8, 1> ReportGainVector() {
  return (Eigen::Matrix<double, 8, 1>() << -9.0716e-3, 3.6000e-3, 2.0000e-3, -2.3008e-4,
          -6.4060e-2, 1.9892e-2, 2.7535e-3, 1.5554e-3)
      .finished();
}

/// The tau2 column of the table in 3.5 with Theta3 - pi/2 (errata).
inline State ReportTau2Deviation() {
  return {2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3};
}

}  // namespace antenna::testing_values

#endif  // ANTENNA_TESTS_REPORT_VALUES_H_
