// measured_states: u = -m L^3 sum_i p_i z_(s_i), the feedback of the listed
// states only (design.measured_states); the gains on the others are 0
// (C_y: the rows of I of the listed states, in their order). An engineer's
// first restriction of the report's full-state feedback: what the
// instruments can measure (appendix C: th1, th2 from the two
// accelerometers; th4 at the gimbal; the dish bending th3 - alpha not).

#include <algorithm>
#include <stdexcept>

#include "design/controller_registry.h"

namespace antenna {

GainStructure MakeMeasuredStatesStructure(const ControllerOptions& options, double normalization_kgm2) {
  const std::vector<std::string>& names = DesignStateNames();
  const std::vector<std::string>& measured = options.measured_states;
  if (measured.empty() || measured.size() > names.size()) {
    throw std::invalid_argument("measured_states: 1 to 8 of the design states are needed");
  }
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(measured.size()), 8);
  std::vector<std::string> parameters;
  for (size_t i = 0; i < measured.size(); ++i) {
    const auto it = std::find(names.begin(), names.end(), measured[i]);
    if (it == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument("measured_states: '" + measured[i] + "' is not a design state (" + list + ")");
    }
    const auto j = it - names.begin();
    if (c.col(j).any()) throw std::invalid_argument("measured_states: " + measured[i] + " is listed twice");
    c(static_cast<Eigen::Index>(i), j) = 1.0;
    std::string parameter = "g";  // not "g" + to_string: GCC 12's -Wrestrict false positive
    parameter += std::to_string(j + 1);
    parameters.push_back(parameter);
  }
  return GainStructure("measured_states", c, measured, parameters, normalization_kgm2,
                       options.measurement_filter_rad_s);
}

}  // namespace antenna
