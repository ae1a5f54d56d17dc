#ifndef ANTENNA_TESTS_FORMULATION_CHECK_H_
#define ANTENNA_TESTS_FORMULATION_CHECK_H_

// The check every formulation test makes of its derivatives: the
// constraint Jacobian and the objective's gradient at x against central
// differences (h = 1e-6 in the scaled variables by default).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "design/formulation.h"

namespace antenna {

/// A central difference is accurate to h^2 f''' plus the rows' rounding
/// over 2h. The 4-DOF rows are O(1) (logarithms, damping ratios, scaled
/// torques, decay factors): 1e-5, relative to the derivative where it is
/// above 1 (the decay product rows reach 70 on the consistent EIGOP gains).
/// The rounding term r |c_i| / h, r = 1e-13 by default (500 machine
/// epsilons of the row, for the eigenvalues' conditioning), adds 1e-7
/// there. A stiff loop wants a larger h and r: on the FE mast the
/// eigenvalues carry about 16 eps |A| (|A| ~ omega_max^2), so a decay
/// product row |lambda|^2 carries 32 eps omega_max relative, 2e-12 at
/// 280 rad/s.
inline void ExpectDerivativesMatchCentralDifferences(const GainFormulation& f, const std::vector<double>& x,
                                                     const std::string& label, double h = 1e-6,
                                                     double row_rounding = 1e-13) {
  const int n = f.num_variables(), m = f.num_constraints();
  std::vector<double> c(m), jac(static_cast<size_t>(m) * n), cp(m), cm(m), grad(n);
  FormulationWorkspace w;
  f.Constraints(x.data(), c.data(), jac.data(), &w);
  ASSERT_FALSE(w.failed) << label << ": the closed loop cannot be evaluated at x";
  f.Objective(x.data(), grad.data());
  for (int j = 0; j < n; ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    f.Constraints(xp.data(), cp.data(), nullptr, &w);
    f.Constraints(xm.data(), cm.data(), nullptr, &w);
    for (int i = 0; i < m; ++i) {
      const double d = jac[static_cast<size_t>(i) * n + j];
      const double rounding = row_rounding * std::max({std::abs(c[i]), std::abs(cp[i]), std::abs(cm[i])}) / h;
      EXPECT_NEAR(d, (cp[i] - cm[i]) / (2 * h), 1e-5 * std::max(1.0, std::abs(d)) + rounding)
          << label << " row " << i << " variable " << j;
    }
    const double fd = (f.Objective(xp.data(), nullptr) - f.Objective(xm.data(), nullptr)) / (2 * h);
    EXPECT_NEAR(grad[j], fd, 1e-6 * std::max(1.0, std::abs(fd))) << label << " objective, variable " << j;
  }
}

}  // namespace antenna

#endif  // ANTENNA_TESTS_FORMULATION_CHECK_H_
