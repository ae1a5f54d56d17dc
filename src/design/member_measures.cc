#include "design/member_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "design/closed_loop_response.h"
#include "design/torque_peaks.h"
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

double ConstraintGridPeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  if (f.torque_constraint != TorqueConstraint::kSampled) {
    TorquePeakOptions p;
    p.coarse_samples = f.samples;
    p.max_peaks = 1;
    p.with_gradient = false;
    const std::vector<TorquePeak> peaks = ClosedLoopTorquePeaks(plant, gains, f.initial_deviation, f.horizon_s, p);
    return peaks.empty() ? 0.0 : std::abs(peaks.front().torque_Nm);
  }
  const TorqueSamples u = ClosedLoopTorque(plant, gains, f.initial_deviation, f.horizon_s, f.samples, false);
  double peak = 0.0;
  for (double v : u.torque_Nm) peak = std::max(peak, std::abs(v));
  return peak;
}

MemberMeasures MeasureMember(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  MemberMeasures m;
  m.closed_loop = AnalyzeClosedLoop(plant, gains);
  m.fine_peak_torque_Nm = FinePeakTorque(plant, gains, f);
  return m;
}

double DecayBound(const FormulationMember& member, const FormulationOptions& options, const double* slack) {
  return member.weight == 0.0 ? member.constraint_decay_rate_per_s
         : slack              ? member.weight * *slack
                              : options.min_decay_rate_per_s;
}

double DecayViolation(const MemberMeasures& m, const FormulationOptions& options, const FormulationMember& member) {
  return DecayBound(member, options, nullptr) - m.closed_loop.slowest_decay_rate_per_s;
}

double DecayRelativeShortfall(const MemberMeasures& m, const FormulationOptions& options) {
  return (options.min_decay_rate_per_s - m.closed_loop.slowest_decay_rate_per_s) /
         std::max(options.min_decay_rate_per_s, 1e-3);
}

double WorstWeightedDecay(const std::vector<FormulationMember>& members, const std::vector<MemberMeasures>& measures,
                          int* worst_member) {
  double value = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < members.size(); ++k) {
    if (members[k].weight == 0.0) continue;  // a constraint member: not in the objective
    const double decay = measures[k].closed_loop.slowest_decay_rate_per_s / members[k].weight;
    if (decay < value) {
      value = decay;
      *worst_member = static_cast<int>(k);
    }
  }
  return value;
}

double DecayObjectiveShortfall(double J, const MemberMeasures& m, double weight) {
  return (J - m.closed_loop.slowest_decay_rate_per_s / weight) / std::max(std::abs(J), 1e-3);
}

}  // namespace antenna
