#include "design/formulation.h"

#include <algorithm>
#include <complex>
#include <cmath>
#include <stdexcept>

#include "design/closed_loop_response.h"
#include "design/torque_peaks.h"

namespace antenna {

const char* ToString(FormulationKind kind) {
  switch (kind) {
    case FormulationKind::kMinNorm: return "min_norm";
    case FormulationKind::kMaxDecay: return "max_decay";
    case FormulationKind::kMinPeakTorque: return "min_peak_torque";
  }
  return "unknown";
}

bool FormulationOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(min_damping_ratio > 0.0 && min_damping_ratio < 1.0)) return fail("min_damping_ratio: must be in (0, 1)");
  if (!(max_torque_Nm > 0.0 && max_torque_Nm <= 1e4)) return fail("max_torque_Nm: must be in (0, 1e4] Nm");
  if (!(horizon_s > 0.0 && horizon_s <= kMaxHorizonS)) return fail("horizon_s: must be in (0, 10000] s");
  if (samples < 2 || samples > kMaxSamples) return fail("samples: must be between 2 and 20001");
  if (!(weights.array() > 0.0).all() || !(weights.array() <= 1e12).all()) return fail("weights: each must be in (0, 1e12]");
  if (!reference_gains.allFinite() || reference_gains.cwiseAbs().maxCoeff() > kMaxGainReportUnits) {
    return fail("reference_gains: each must be finite with |g| <= 10 (report units)");
  }
  if (!(gain_bound > 0.0 && gain_bound <= 1e3)) return fail("gain_bound: must be in (0, 1000]");
  for (int k = 0; k < 4; ++k) {
    if (!(omega_min_rad_s[k] >= 0.0) || !(omega_max_rad_s[k] > omega_min_rad_s[k])) {
      return fail("omega_windows_rad_s: each window needs 0 <= lo < hi");
    }
  }
  if (!(torque_limit_factor > 0.0 && torque_limit_factor <= 1.0)) return fail("torque_limit_factor: must be in (0, 1]");
  if (max_peaks < 1 || max_peaks > 1000) return fail("max_peaks: must be between 1 and 1000");
  return true;
}

GainFormulation::GainFormulation(const DesignPlant& plant, const FormulationOptions& options)
    : plant_(plant), options_(options), has_slack_(options.kind != FormulationKind::kMinNorm) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

// Decay constraints: one per real eigenvalue and per conjugate pair.
constexpr int kDecayConstraints = 8;

int GainFormulation::num_constraints() const {
  const int torque =
      options_.torque_constraint == TorqueConstraint::kSampled ? 2 * options_.samples : options_.max_peaks;
  // Damping rows (4) and frequency-window rows (2 x 4), or decay rows.
  return options_.kind == FormulationKind::kMaxDecay ? kDecayConstraints + torque : 12 + torque;
}

std::vector<double> GainFormulation::LowerBounds() const {
  std::vector<double> lb(num_variables());
  const double bound = options_.gain_bound * variable_scale_.maxCoeff();
  for (int i = 0; i < 8; ++i) lb[i] = -bound / variable_scale_(i);
  if (has_slack_) lb[8] = options_.kind == FormulationKind::kMaxDecay ? -10.0 : 0.0;
  return lb;
}

std::vector<double> GainFormulation::UpperBounds() const {
  std::vector<double> ub(num_variables());
  const double bound = options_.gain_bound * variable_scale_.maxCoeff();
  for (int i = 0; i < 8; ++i) ub[i] = bound / variable_scale_(i);
  if (has_slack_) ub[8] = options_.kind == FormulationKind::kMaxDecay ? 10.0 : 1e3;
  return ub;
}

Vector8d GainFormulation::Gains(const double* x) const {
  return variable_scale_.cwiseProduct(Vector8d(x));
}

std::vector<double> GainFormulation::StartingPoint(const Vector8d& gains) const {
  const double largest = std::max(gains.cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < 8; ++i) variable_scale_(i) = std::max(std::abs(gains(i)), 1e-2 * largest);
  const Vector8d xs = gains.cwiseQuotient(variable_scale_);
  std::vector<double> x(xs.data(), xs.data() + 8);
  {
    const ModalAnalysis a = AnalyzeModes(plant_.A(), plant_.ClosedLoopB(gains));
    const double w_max = a.eigenvalues.imag().cwiseAbs().maxCoeff();
    const double h = options_.horizon_s / (options_.samples - 1);
    torque_margin_ = options_.torque_constraint == TorqueConstraint::kLocalReduction
                         ? options_.torque_limit_factor
                         : (w_max * h < 2.0 ? std::cos(0.5 * w_max * h) : 0.5) * options_.torque_limit_factor;
  }
  if (options_.kind == FormulationKind::kMinNorm) {
    const Vector8d d = gains - options_.reference_gains;
    const double f = 0.5 * d.dot(options_.weights.cwiseProduct(d));
    objective_scale_ = f > 0.0 ? 1.0 / f : 1.0;
    return x;
  }
  if (options_.kind == FormulationKind::kMaxDecay) {
    x.push_back(0.0);
    const ModalAnalysis a = AnalyzeModes(plant_.A(), plant_.ClosedLoopB(gains));
    x[8] = (-a.eigenvalues.real()).minCoeff();
  } else {
    x.push_back(0.0);
    double peak = 0.0;
    if (options_.torque_constraint == TorqueConstraint::kLocalReduction) {
      TorquePeakOptions o;
      o.coarse_samples = options_.samples;
      o.max_peaks = 1;
      o.with_gradient = false;
      const std::vector<TorquePeak> peaks =
          ClosedLoopTorquePeaks(plant_, gains, options_.initial_deviation, options_.horizon_s, o);
      if (!peaks.empty()) peak = std::abs(peaks.front().torque_Nm);
    } else {
      const TorqueSamples u = ClosedLoopTorque(plant_, gains, options_.initial_deviation,
                                               options_.horizon_s, options_.samples, false);
      for (double v : u.torque_Nm) peak = std::max(peak, std::abs(v));
    }
    x[8] = peak / (options_.max_torque_Nm * torque_margin_);
  }
  return x;
}

double GainFormulation::Objective(const double* x, double* grad) const {
  const int n = num_variables();
  switch (options_.kind) {
    case FormulationKind::kMinNorm: {
      const Vector8d d = Gains(x) - options_.reference_gains;
      if (grad) {  // df/dx = df/dg * c
        const Vector8d gd =
            objective_scale_ * options_.weights.cwiseProduct(d).cwiseProduct(variable_scale_);
        std::copy(gd.data(), gd.data() + 8, grad);
      }
      return objective_scale_ * 0.5 * d.dot(options_.weights.cwiseProduct(d));
    }
    case FormulationKind::kMaxDecay:  // maximize s = minimize -s
      if (grad) {
        std::fill(grad, grad + n, 0.0);
        grad[8] = -1.0;
      }
      return -x[8];
    case FormulationKind::kMinPeakTorque:  // minimize s (in units of u_max)
      if (grad) {
        std::fill(grad, grad + n, 0.0);
        grad[8] = 1.0;
      }
      return x[8];
  }
  return 0.0;
}

void GainFormulation::Evaluate(const double* x, bool gradient) const {
  const int n = num_variables();
  if (static_cast<int>(cached_x_.size()) == n && std::equal(x, x + n, cached_x_.begin()) &&
      (cached_gradient_ || !gradient)) {
    return;
  }
  ++evaluations_;
  const int m = num_constraints();
  c_.assign(m, 0.0);
  jac_.assign(static_cast<size_t>(m) * n, 0.0);
  cached_x_.assign(x, x + n);
  cached_gradient_ = gradient;
  const Vector8d g = Gains(x);
  ClosedLoopEigen ce;
  try {
    ce = ClosedLoopEigenSensitivities(plant_, g);
  } catch (const std::exception&) {
    // Where the closed loop cannot be evaluated, report every constraint as
    // violated (the solver must step back); no gradient information.
    std::fill(c_.begin(), c_.end(), 1e3);
    return;
  }
  int row = 0;
  if (options_.kind == FormulationKind::kMaxDecay) {
    // s + Re lambda_k <= 0: real eigenvalues, and one row per conjugate pair
    // (its two members have the same real part); unused rows stay at -1.
    for (Eigen::Index k = 0; k < 8; ++k) {
      const std::complex<double> l = ce.analysis.eigenvalues(k);
      if (l.imag() < -ce.analysis.zero_tolerance) continue;
      c_[row] = x[8] + l.real();
      for (int j = 0; j < 8; ++j) jac_[row * n + j] = ce.gradients(k, j).real() * variable_scale_(j);
      jac_[row * n + 8] = 1.0;
      ++row;
    }
    for (; row < kDecayConstraints; ++row) c_[row] = -1.0;
  } else {
    // beta_min - beta_k <= 0 for the four oscillatory modes (by frequency);
    // a mode that no longer oscillates counts as beta = 1.
    std::vector<int> upper;
    for (Eigen::Index k = 0; k < 8; ++k)
      if (ce.analysis.eigenvalues(k).imag() > ce.analysis.zero_tolerance) upper.push_back(static_cast<int>(k));
    std::sort(upper.begin(), upper.end(), [&](int a, int b) {
      return ce.analysis.eigenvalues(a).imag() < ce.analysis.eigenvalues(b).imag();
    });
    for (int k = 0; k < 4; ++k, ++row) {
      if (k >= static_cast<int>(upper.size())) {
        c_[row] = options_.min_damping_ratio - 1.0;
        continue;
      }
      const std::complex<double> l = ce.analysis.eigenvalues(upper[k]);
      c_[row] = options_.min_damping_ratio + l.real() / std::abs(l);
      const Eigen::Matrix<double, 1, 8> db = DampingRatioGradient(l, ce.gradients.row(upper[k]));
      for (int j = 0; j < 8; ++j) jac_[row * n + j] = -db(j) * variable_scale_(j);
    }
    // omega_min,k - omega_k <= 0 and omega_k - omega_max,k <= 0 [rad/s];
    // a side without a window is the constant row -1.
    for (int k = 0; k < 4; ++k) {
      const bool has = k < static_cast<int>(upper.size());
      const std::complex<double> l = has ? ce.analysis.eigenvalues(upper[k]) : 0.0;
      const double lo = options_.omega_min_rad_s[k], hi = options_.omega_max_rad_s[k];
      for (int side = 0; side < 2; ++side, ++row) {
        const bool active = has && (side == 0 ? lo > 0.0 : std::isfinite(hi));
        if (!active) {
          c_[row] = has || side == 1 || lo == 0.0 ? -1.0 : lo;  // a lost mode misses its window
          continue;
        }
        const double sign = side == 0 ? -1.0 : 1.0;
        c_[row] = side == 0 ? lo - l.imag() : l.imag() - hi;
        for (int j = 0; j < 8; ++j)
          jac_[row * n + j] = sign * ce.gradients(upper[k], j).imag() * variable_scale_(j);
      }
    }
  }
  const double scale = 1.0 / options_.max_torque_Nm;
  const bool epigraph = options_.kind == FormulationKind::kMinPeakTorque;
  const double bound = (epigraph ? x[8] : 1.0) * torque_margin_;
  if (options_.torque_constraint == TorqueConstraint::kLocalReduction) {
    // One row per peak: |u(t_k*)| / u_max - (1 or s) <= 0; the gradient at
    // the refined peak is exact (envelope theorem); unused rows are -1.
    TorquePeakOptions o;
    o.coarse_samples = options_.samples;
    o.max_peaks = options_.max_peaks;
    o.with_gradient = gradient;
    const std::vector<TorquePeak> peaks =
        ClosedLoopTorquePeaks(plant_, g, options_.initial_deviation, options_.horizon_s, o);
    for (int k = 0; k < options_.max_peaks; ++k, ++row) {
      if (k >= static_cast<int>(peaks.size())) {
        c_[row] = -1.0;
        continue;
      }
      const double sign = peaks[k].torque_Nm >= 0.0 ? 1.0 : -1.0;
      c_[row] = std::min(1e3, scale * sign * peaks[k].torque_Nm - bound);
      if (gradient) {
        for (int j = 0; j < 8; ++j) jac_[row * n + j] = scale * sign * peaks[k].gradient(j) * variable_scale_(j);
        if (epigraph) jac_[row * n + 8] = -torque_margin_;
      }
    }
    return;
  }
  // Torque samples: (+-u_i - U) / u_max <= 0 with U = u_max or s.
  const TorqueSamples u = ClosedLoopTorque(plant_, g, options_.initial_deviation,
                                           options_.horizon_s, options_.samples, gradient);
  for (int i = 0; i < options_.samples; ++i) {
    for (int sign : {1, -1}) {
      c_[row] = std::min(1e3, scale * sign * u.torque_Nm[i] - bound);
      if (gradient) {
        for (int j = 0; j < 8; ++j)
          jac_[row * n + j] = scale * sign * u.gradient[i](j) * variable_scale_(j);
        if (epigraph) jac_[row * n + 8] = -torque_margin_;
      }
      ++row;
    }
  }
}

void GainFormulation::Constraints(const double* x, double* c, double* jac) const {
  Evaluate(x, jac != nullptr);
  std::copy(c_.begin(), c_.end(), c);
  if (jac) std::copy(jac_.begin(), jac_.end(), jac);
}

}  // namespace antenna
