// min_norm: min 1/2 (g - g_ref)^T W (g - g_ref) subject to every block
// (decay to sigma_min, damping, windows, torque <= u_max): the report's
// minimum-norm problem (5.62) with the torque limit it could not impose.
// The solver's f is scaled by 1 / f(start).

#include <limits>
#include <memory>

#include "design/formulation_registry.h"

namespace antenna {
namespace {

double Norm(const FormulationOptions& o, const Vector8d& g) {
  const Vector8d d = g - o.reference_gains;
  return 0.5 * d.dot(o.weights.cwiseProduct(d));
}

class MinNormObjective final : public DesignObjective {
 public:
  const char* name() const override { return "min_norm"; }
  const char* unit() const override { return "report units^2"; }
  ObjectiveSense sense() const override { return ObjectiveSense::kMinimize; }
  std::vector<std::string> blocks() const override { return {"decay", "damping", "windows", "torque"}; }
  std::vector<std::string> keys() const override { return {"reference_gains", "weights"}; }

  double ScaleAt(const FormulationOptions& o, const Vector8d& start_gains) const override {
    const double f = Norm(o, start_gains);
    return f > 0.0 ? 1.0 / f : 1.0;
  }

  double Value(const ObjectiveInput& in, double* grad) const override {
    const FormulationOptions& o = in.options;
    const Vector8d d = in.gains - o.reference_gains;
    if (grad) {  // df/dp = G^T scale W (g - g_ref); df/ds = 0
      const Vector8d gd = in.scale * o.weights.cwiseProduct(d);
      const Eigen::Index np = in.parameters.size();
      for (Eigen::Index i = 0; i < np; ++i) grad[i] = in.gain_map.col(i).dot(gd);
      grad[np] = 0.0;
    }
    return in.scale * 0.5 * d.dot(o.weights.cwiseProduct(d));
  }

  double Recheck(const std::vector<FormulationMember>&, const std::vector<MemberMeasures>&,
                 const FormulationOptions& o, const Vector8d& gains, int*) const override {
    return Norm(o, gains);
  }

  // The norm is the controller's, not a member's: it asks nothing of one.
  double RelativeShortfall(double, const MemberMeasures&, double) const override {
    return -std::numeric_limits<double>::infinity();
  }
};

}  // namespace

std::unique_ptr<DesignObjective> MakeMinNormObjective() { return std::make_unique<MinNormObjective>(); }

}  // namespace antenna
