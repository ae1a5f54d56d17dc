#include "design/member_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "design/closed_loop_response.h"
#include "design/torque_peaks.h"
#include "linear/eigen_analysis.h"

namespace antenna {

ClosedLoopReport AnalyzeClosedLoop(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p) {
  const ModalAnalysis a = AnalyzeModes(loop.e, loop.ClosedLoopB(p));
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
  for (int k : OscillatoryByFrequency(a)) r.oscillatory_omega_rad_s.push_back(a.eigenvalues(k).imag());
  r.stable = r.slowest_decay_rate_per_s > kStabilityFloorPerS;
  return r;
}

ClosedLoopReport AnalyzeClosedLoop(const DesignPlant& plant, const Vector8d& gains) {
  return AnalyzeClosedLoop(plant.StateFeedbackLoop(), gains);
}

double FinePeakTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                      const FormulationOptions& f) {
  const TorqueSamples fine = LoopTorque(loop, p, x0, f.horizon_s, 10 * (f.samples - 1) + 1, false);
  double peak = 0.0;
  for (double u : fine.torque_Nm) {
    if (!std::isfinite(u)) return std::numeric_limits<double>::infinity();
    peak = std::max(peak, std::abs(u));
  }
  return peak;
}

double FinePeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  return FinePeakTorque(plant.StateFeedbackLoop(), gains, f.initial_deviation, f);
}

double ConstraintGridPeakTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                                const FormulationOptions& f) {
  if (f.torque_constraint != TorqueConstraint::kSampled) {
    TorquePeakOptions o;
    o.coarse_samples = f.samples;
    o.max_peaks = 1;
    o.with_gradient = false;
    const std::vector<TorquePeak> peaks = LoopTorquePeaks(loop, p, x0, f.horizon_s, o);
    return peaks.empty() ? 0.0 : std::abs(peaks.front().torque_Nm);
  }
  const TorqueSamples u = LoopTorque(loop, p, x0, f.horizon_s, f.samples, false);
  double peak = 0.0;
  for (double v : u.torque_Nm) peak = std::max(peak, std::abs(v));
  return peak;
}

double ConstraintGridPeakTorque(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  return ConstraintGridPeakTorque(plant.StateFeedbackLoop(), gains, f.initial_deviation, f);
}

MemberMeasures MeasureMember(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                             const FormulationOptions& f) {
  MemberMeasures m;
  m.closed_loop = AnalyzeClosedLoop(loop, p);
  m.fine_peak_torque_Nm = FinePeakTorque(loop, p, x0, f);
  return m;
}

MemberMeasures MeasureMember(const DesignPlant& plant, const Vector8d& gains, const FormulationOptions& f) {
  return MeasureMember(plant.StateFeedbackLoop(), gains, f.initial_deviation, f);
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
