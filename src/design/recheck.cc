#include "design/recheck.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "design/closed_loop_response.h"
#include "linear/eigen_analysis.h"

namespace antenna {

ClosedLoopReport AnalyzeClosedLoop(const DesignPlant& plant, const Vector8d& gains) {
  const ModalAnalysis a = AnalyzeModes(plant.A(), plant.ClosedLoopB(gains));
  ClosedLoopReport r;
  r.slowest_decay_rate_per_s = 1e300;
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) {
    r.eigenvalues.push_back(a.eigenvalues(k));
    r.slowest_decay_rate_per_s = std::min(r.slowest_decay_rate_per_s, -a.eigenvalues(k).real());
  }
  for (const Mode& m : a.modes) {
    r.omega_rad_s.push_back(m.omega_rad_s);
    r.damping_ratios.push_back(m.kind == ModeKind::kOscillatory ? m.damping_ratio
                                                                : (m.kind == ModeKind::kReal ? 1.0 : 0.0));
  }
  r.stable = r.slowest_decay_rate_per_s > 0.0;
  return r;
}

double FinePeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  const TorqueSamples fine =
      ClosedLoopTorque(plant, gains, f.initial_deviation, f.horizon_s, 10 * (f.samples - 1) + 1, false);
  double peak = 0.0;
  for (double u : fine.torque_Nm) {
    if (!std::isfinite(u)) return std::numeric_limits<double>::infinity();
    peak = std::max(peak, std::abs(u));
  }
  return peak;
}

double ConstraintViolation(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f,
                           const ClosedLoopReport& cl) {
  double violation = 0.0;
  if (f.kind != FormulationKind::kMinPeakTorque) {
    violation = std::max(violation, FinePeakTorque(plant, gains, f) - f.max_torque_Nm);
  }
  if (f.kind != FormulationKind::kMaxDecay) {
    for (size_t k = 0; k < cl.damping_ratios.size(); ++k) {
      violation = std::max(violation, f.min_damping_ratio - cl.damping_ratios[k]);
      const double w = cl.omega_rad_s[k];
      violation = std::max(violation, f.omega_min_rad_s[k] - w);
      if (std::isfinite(f.omega_max_rad_s[k])) violation = std::max(violation, w - f.omega_max_rad_s[k]);
    }
    violation = std::max(violation, f.min_decay_rate_per_s - cl.slowest_decay_rate_per_s);
  }
  if (!cl.stable) violation = std::max(violation, -cl.slowest_decay_rate_per_s);
  return std::max(0.0, violation);
}

MembersRecheck RecheckMembers(const std::vector<FormulationMember>& members, const Vector8d& gains,
                              const FormulationOptions& f) {
  MembersRecheck r;
  const Vector8d d = gains - f.reference_gains;
  r.objective = f.kind == FormulationKind::kMaxDecay        ? std::numeric_limits<double>::infinity()
                : f.kind == FormulationKind::kMinPeakTorque ? 0.0
                                                            : 0.5 * d.dot(f.weights.cwiseProduct(d));
  for (size_t k = 0; k < members.size(); ++k) {
    const FormulationMember& m = members[k];
    FormulationOptions o = f;
    o.initial_deviation = m.initial_deviation;
    const ClosedLoopReport cl = AnalyzeClosedLoop(m.plant, gains);
    if (m.weight == 0.0) {  // a constraint member: its sigma and u_max only
      double v = std::max(m.constraint_decay_rate_per_s - cl.slowest_decay_rate_per_s,
                          FinePeakTorque(m.plant, gains, o) - f.max_torque_Nm);
      if (!cl.stable) v = std::max(v, -cl.slowest_decay_rate_per_s);
      r.constraint_violation = std::max(r.constraint_violation, v);
      continue;
    }
    r.constraint_violation = std::max(r.constraint_violation, ConstraintViolation(m.plant, gains, o, cl));
    if (f.kind == FormulationKind::kMaxDecay && cl.slowest_decay_rate_per_s / m.weight < r.objective) {
      r.objective = cl.slowest_decay_rate_per_s / m.weight;
      r.worst_member = static_cast<int>(k);
    } else if (f.kind == FormulationKind::kMinPeakTorque) {
      const double peak = m.weight * FinePeakTorque(m.plant, gains, o);
      if (!(peak <= r.objective)) {  // a non-finite peak is the worst
        r.objective = peak;
        r.worst_member = static_cast<int>(k);
      }
    }
  }
  return r;
}

}  // namespace antenna
