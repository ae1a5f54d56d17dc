#include "jobs/kind_support.h"

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <stdexcept>

#include "jobs/job_kind.h"
#include "linear/linearization.h"

namespace antenna {

AntennaModel MakeModel(const Problem& problem, double pitch_angle_rad) {
  try {
    AntennaModel model(problem.system, problem.variant);
    const LinearizedSystem s = Linearize(model, pitch_angle_rad);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(s.mass, Eigen::EigenvaluesOnly);
    const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
    if (!(lo > 0.0) || !(hi / lo < 1e12)) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "the mass matrix is ill-conditioned (eigenvalues %.3g to %.3g kg m^2): masses and "
                    "lengths are out of proportion for this model",
                    lo, hi);
      throw JobInputError("model", buf);
    }
    return model;
  } catch (const std::invalid_argument& e) {
    throw JobInputError("model", e.what());
  }
}

void SetIntegrationEnding(const IntegrationResult& integration, const std::string& what, JobOutcome* out) {
  out->termination = ToString(integration.termination);
  if (!integration.completed()) {
    out->success = false;
    out->failure = what + " ended with " + out->termination + ": " + integration.message;
  }
}

}  // namespace antenna
