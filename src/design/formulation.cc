#include "design/formulation.h"

#include <algorithm>
#include <complex>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "design/closed_loop_response.h"
#include "design/torque_peaks.h"

namespace antenna {

FormulationKind FormulationKindOf(const std::string& method) {
  if (const std::optional<FormulationKind> kind = kFormulationKindNames.Parse(method)) return *kind;
  throw std::invalid_argument("design.method: '" + method + "' is not an optimization method (" +
                              kFormulationKindNames.List() + ")");
}


bool FormulationOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(min_damping_ratio > 0.0 && min_damping_ratio < 1.0)) return fail("min_damping_ratio: must be in (0, 1)");
  if (!(min_decay_rate_per_s >= 0.0 && min_decay_rate_per_s <= 10.0)) return fail("min_decay_rate_per_s: must be in [0, 10] 1/s");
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
  if (!(aggregation_rho >= 1.0 && aggregation_rho <= 1e6)) return fail("aggregation_rho: must be in [1, 1e6]");
  return true;
}

std::vector<ConstraintBlock> FormulationBlocks(FormulationKind kind) {
  switch (kind) {
    case FormulationKind::kMaxDecay:
      return {ConstraintBlock::kDecay, ConstraintBlock::kTorque};
    case FormulationKind::kMinNorm:
    case FormulationKind::kMinPeakTorque:
      return {ConstraintBlock::kDecay, ConstraintBlock::kDamping, ConstraintBlock::kWindows, ConstraintBlock::kTorque};
  }
  return {};
}

namespace {

constexpr int kEigenvalues = 8;  // decay rows: one per eigenvalue
constexpr int kModes = 4;        // damping rows
constexpr int kWindowRows = 8;   // two sides per mode

int BlockRows(ConstraintBlock block, const FormulationOptions& o) {
  switch (block) {
    case ConstraintBlock::kDecay: return kEigenvalues;
    case ConstraintBlock::kDamping: return kModes;
    case ConstraintBlock::kWindows: return kWindowRows;
    case ConstraintBlock::kTorque:
      return o.torque_constraint == TorqueConstraint::kSampled      ? 2 * o.samples
             : o.torque_constraint == TorqueConstraint::kAggregated ? 1
                                                                    : o.max_peaks;
  }
  return 0;
}

double PeakTorque(const DesignPlant& plant, const Vector8d& g, const FormulationOptions& o) {
  if (o.torque_constraint != TorqueConstraint::kSampled) {
    TorquePeakOptions p;
    p.coarse_samples = o.samples;
    p.max_peaks = 1;
    p.with_gradient = false;
    const std::vector<TorquePeak> peaks = ClosedLoopTorquePeaks(plant, g, o.initial_deviation, o.horizon_s, p);
    return peaks.empty() ? 0.0 : std::abs(peaks.front().torque_Nm);
  }
  const TorqueSamples u = ClosedLoopTorque(plant, g, o.initial_deviation, o.horizon_s, o.samples, false);
  double peak = 0.0;
  for (double v : u.torque_Nm) peak = std::max(peak, std::abs(v));
  return peak;
}

}  // namespace

GainFormulation::GainFormulation(const DesignPlant& plant, const FormulationOptions& options,
                                 const Vector8d& start_gains)
    : GainFormulation(std::vector<FormulationMember>{{plant, options.initial_deviation, 1.0}}, options, start_gains) {}

GainFormulation::GainFormulation(std::vector<FormulationMember> members, const FormulationOptions& options,
                                 const Vector8d& start_gains)
    : members_(std::move(members)),
      options_(options),
      blocks_(FormulationBlocks(options.kind)),
      has_slack_(options.kind != FormulationKind::kMinNorm) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  if (!start_gains.allFinite()) throw std::invalid_argument("start gains: must be finite");
  if (members_.empty()) throw std::invalid_argument("members: at least one model is needed");
  bool performance = false;
  for (const FormulationMember& m : members_) {
    if (!(m.weight >= 0.0 && m.weight <= 1e3)) throw std::invalid_argument("members: each weight must be in [0, 1000]");
    if (!(m.constraint_decay_rate_per_s >= 0.0 && m.constraint_decay_rate_per_s <= 10.0)) {
      throw std::invalid_argument("members: constraint_decay_rate_per_s must be in [0, 10] 1/s");
    }
    if (!m.initial_deviation.allFinite()) throw std::invalid_argument("members: initial states must be finite");
    performance = performance || m.weight > 0.0;
  }
  if (!performance && options_.kind != FormulationKind::kMinNorm) {
    throw std::invalid_argument("members: max_decay and min_peak_torque need a member with a weight above 0");
  }
  for (ConstraintBlock b : blocks_) rows_per_member_ += BlockRows(b, options_);
  num_constraints_ = rows_per_member_ * static_cast<int>(members_.size());

  const double largest = std::max(start_gains.cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < 8; ++i) variable_scale_(i) = std::max(std::abs(start_gains(i)), 1e-2 * largest);
  const Vector8d xs = start_gains.cwiseQuotient(variable_scale_);
  start_.assign(xs.data(), xs.data() + 8);
  const double h = options_.horizon_s / (options_.samples - 1);
  for (const FormulationMember& m : members_) {
    // Throws where the start's closed loop has no eigendecomposition.
    const ModalAnalysis a = AnalyzeModes(m.plant.A(), m.plant.ClosedLoopB(start_gains));
    const double w_max = a.eigenvalues.imag().cwiseAbs().maxCoeff();
    const double margin = options_.torque_constraint != TorqueConstraint::kSampled
                              ? options_.torque_limit_factor
                              : (w_max * h < 2.0 ? std::cos(0.5 * w_max * h) : 0.5) * options_.torque_limit_factor;
    torque_margin_.push_back(margin);
  }
  if (options_.kind == FormulationKind::kMinNorm) {
    const Vector8d d = start_gains - options_.reference_gains;
    const double f = 0.5 * d.dot(options_.weights.cwiseProduct(d));
    objective_scale_ = f > 0.0 ? 1.0 / f : 1.0;
  } else {
    start_.push_back(TightSlack(start_gains));
  }
}

double GainFormulation::TightSlack(const Vector8d& gains) const {
  double worst_decay = std::numeric_limits<double>::infinity(), worst_peak = 0.0;
  for (size_t k = 0; k < members_.size(); ++k) {
    const FormulationMember& m = members_[k];
    if (m.weight == 0.0) continue;  // a constraint member: not in the objective
    // Throws where the closed loop has no eigendecomposition.
    const ModalAnalysis a = AnalyzeModes(m.plant.A(), m.plant.ClosedLoopB(gains));
    worst_decay = std::min(worst_decay, (-a.eigenvalues.real()).minCoeff() / m.weight);
    if (options_.kind == FormulationKind::kMinPeakTorque) {
      FormulationOptions o = options_;
      o.initial_deviation = m.initial_deviation;
      worst_peak = std::max(worst_peak, m.weight * PeakTorque(m.plant, gains, o) / (options_.max_torque_Nm * torque_margin_[k]));
    }
  }
  // min_peak_torque: s > 0 (its logarithm is taken); gains that need no
  // torque at all (z0 = 0) are at the lower bound.
  return options_.kind == FormulationKind::kMaxDecay ? worst_decay : std::max(1e-6, worst_peak);
}

std::vector<double> GainFormulation::WithTightSlack(const double* x) const {
  std::vector<double> out(x, x + num_variables());
  if (has_slack_) out[8] = TightSlack(Gains(x));
  return out;
}

std::vector<double> GainFormulation::LowerBounds() const {
  std::vector<double> lb(num_variables());
  const double bound = options_.gain_bound * variable_scale_.maxCoeff();
  for (int i = 0; i < 8; ++i) lb[i] = -bound / variable_scale_(i);
  if (has_slack_) lb[8] = options_.kind == FormulationKind::kMaxDecay ? -10.0 : 1e-6;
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
  return variable_scale_.cwiseProduct(Eigen::Map<const Vector8d>(x));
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

void GainFormulation::Evaluate(const double* x, bool gradient, FormulationWorkspace* w) const {
  const int n = num_variables();
  if (static_cast<int>(w->x.size()) == n && std::equal(x, x + n, w->x.begin()) && (w->has_gradient || !gradient)) {
    return;
  }
  ++w->evaluations;
  const int m = num_constraints();
  w->c.assign(m, 0.0);
  w->jac.assign(static_cast<size_t>(m) * n, 0.0);
  w->x.assign(x, x + n);
  w->has_gradient = gradient;
  w->failed = false;
  std::vector<double>& c = w->c;
  std::vector<double>& jac = w->jac;
  const Vector8d g = Gains(x);
  // Where the closed loop cannot be evaluated (no eigendecomposition: a
  // defective closed loop; or a torque that overflows: growth beyond
  // exp(709) over the horizon) every row is +1, of the rows' natural size,
  // without gradient, so that the solvers' merit functions see an
  // infeasible point and shorten the step; Ipopt is told directly.
  const auto fail = [&] {
    std::fill(c.begin(), c.end(), 1.0);
    std::fill(jac.begin(), jac.end(), 0.0);
    w->failed = true;
  };
  int row = 0;
  for (size_t mi = 0; mi < members_.size(); ++mi) {
    const FormulationMember& member = members_[mi];
    const DesignPlant& plant = member.plant;
    const double weight = member.weight;
    ClosedLoopEigen ce;
    try {
      ce = ClosedLoopEigenSensitivities(plant, g);
    } catch (const std::exception&) {
      return fail();
    }
    if (!ce.analysis.eigenvalues.allFinite() || !ce.gradients.allFinite()) return fail();
    using Row = std::pair<double, Eigen::Matrix<double, 1, 9>>;
    // A block of rows sorted by value, largest first (see the file comment).
    const auto put_sorted = [&](std::vector<Row> rows) {
      std::stable_sort(rows.begin(), rows.end(), [](const Row& p, const Row& q) { return p.first > q.first; });
      for (const Row& r : rows) {
        c[row] = r.first;
        for (int j = 0; j < n; ++j) jac[static_cast<size_t>(row) * n + j] = r.second(j);
        ++row;
      }
    };
    const std::vector<int> oscillatory = OscillatoryByFrequency(ce.analysis);
    // A constraint member (w = 0): stability to its sigma and u_max only.
    const bool constraint_member = weight == 0.0;
    const bool epigraph = options_.kind == FormulationKind::kMinPeakTorque && !constraint_member;
    for (ConstraintBlock block : blocks_) {
      if (constraint_member && (block == ConstraintBlock::kDamping || block == ConstraintBlock::kWindows)) {
        for (int k = BlockRows(block, options_); k > 0; --k) c[row++] = -1.0;
        continue;
      }
      switch (block) {
        case ConstraintBlock::kDecay: {
          // One quadratic factor (y - y_i)(y - y_j) per pair of the shifted
          // eigenvalues y = lambda + sigma: a conjugate pair, or two real
          // eigenvalues adjacent in value. Both roots have Re y <= 0 exactly
          // when Re(y_i + y_j)/2 <= 0 and y_i y_j >= 0 (Hurwitz for the
          // quadratic): rows A = Re(y_i + y_j)/2, B = -Re(y_i y_j). These are
          // the factor's coefficients, smooth where a pair coalesces and turns
          // real (where Re lambda itself has a square-root branch point), and
          // a conjugate pair no longer gives two equal rows.
          const bool decay = options_.kind == FormulationKind::kMaxDecay;
          const double sigma = constraint_member ? member.constraint_decay_rate_per_s
                               : decay           ? weight * x[8]
                                                 : options_.min_decay_rate_per_s;
          const Eigen::VectorXcd& l = ce.analysis.eigenvalues;
          std::vector<std::pair<int, int>> pairs;
          std::vector<int> reals;
          for (int k = 0; k < kEigenvalues; ++k) {
            if (l(k).imag() > 0.0) {
              int partner = -1;
              for (int j = 0; j < kEigenvalues; ++j) {
                if (l(j).imag() < 0.0 && (partner < 0 || std::abs(l(j) - std::conj(l(k))) <
                                                              std::abs(l(partner) - std::conj(l(k))))) {
                  partner = j;
                }
              }
              pairs.emplace_back(k, partner);
            } else if (l(k).imag() == 0.0) {
              reals.push_back(k);
            }
          }
          std::sort(reals.begin(), reals.end(), [&](int i, int j) { return l(i).real() > l(j).real(); });
          for (size_t r = 0; r + 1 < reals.size(); r += 2) pairs.emplace_back(reals[r], reals[r + 1]);
          // A complex eigenvalue without its conjugate (cannot happen for a
          // real matrix) would leave the factor undefined.
          if (static_cast<int>(pairs.size()) * 2 != kEigenvalues ||
              std::any_of(pairs.begin(), pairs.end(), [](const std::pair<int, int>& p) { return p.second < 0; })) {
            return fail();
          }
          std::vector<Row> mean_rows, product_rows;
          for (const auto& [i, j] : pairs) {
            const std::complex<double> yi = l(i) + sigma, yj = l(j) + sigma;
            Row a{0.5 * (yi + yj).real(), Eigen::Matrix<double, 1, 9>::Zero()};
            Row b{-(yi * yj).real(), Eigen::Matrix<double, 1, 9>::Zero()};
            for (int q = 0; q < 8; ++q) {
              const std::complex<double> di = ce.gradients(i, q), dj = ce.gradients(j, q);
              a.second(q) = 0.5 * (di + dj).real() * variable_scale_(q);
              b.second(q) = -(yj * di + yi * dj).real() * variable_scale_(q);
            }
            if (decay) {
              a.second(8) = weight;
              b.second(8) = -weight * (yi + yj).real();
            }
            mean_rows.push_back(a);
            product_rows.push_back(b);
          }
          put_sorted(std::move(mean_rows));
          put_sorted(std::move(product_rows));
          break;
        }
        case ConstraintBlock::kDamping: {
          std::vector<Row> rows;
          for (int k = 0; k < kModes; ++k) {
            Row r{options_.min_damping_ratio - 1.0, Eigen::Matrix<double, 1, 9>::Zero()};
            if (k < static_cast<int>(oscillatory.size())) {
              const std::complex<double> l = ce.analysis.eigenvalues(oscillatory[k]);
              r.first = options_.min_damping_ratio - DampingRatio(l);
              const Eigen::Matrix<double, 1, 8> db = DampingRatioGradient(l, ce.gradients.row(oscillatory[k]));
              for (int j = 0; j < 8; ++j) r.second(j) = -db(j) * variable_scale_(j);
            }
            rows.push_back(r);
          }
          put_sorted(std::move(rows));
          break;
        }
        case ConstraintBlock::kWindows:
          for (int k = 0; k < kModes; ++k) {
            const bool has = k < static_cast<int>(oscillatory.size());
            const std::complex<double> l = has ? ce.analysis.eigenvalues(oscillatory[k]) : 0.0;
            const double lo = options_.omega_min_rad_s[k], hi = options_.omega_max_rad_s[k];
            for (int side = 0; side < 2; ++side, ++row) {
              const bool active = has && (side == 0 ? lo > 0.0 : std::isfinite(hi));
              if (!active) {
                c[row] = has || side == 1 || lo == 0.0 ? -1.0 : lo;  // a lost mode misses its window
                continue;
              }
              const double sign = side == 0 ? -1.0 : 1.0;
              c[row] = side == 0 ? lo - l.imag() : l.imag() - hi;
              for (int j = 0; j < 8; ++j)
                jac[static_cast<size_t>(row) * n + j] = sign * ce.gradients(oscillatory[k], j).imag() * variable_scale_(j);
            }
          }
          break;
        case ConstraintBlock::kTorque: {
          const int row_end = row + BlockRows(block, options_);
          const double scale = 1.0 / options_.max_torque_Nm;
          const double bound = epigraph ? x[8] * torque_margin_[mi] / weight : torque_margin_[mi];
          if (options_.torque_constraint != TorqueConstraint::kSampled) {
            // In logarithms, log(|u_k| / u_max) - log(1 or s) <= 0: the same
            // constraint, but a closed loop that grows like exp(sigma t) gives
            // rows of size sigma T instead of exp(sigma T), with a gradient
            // that still points back. Peaks come largest first.
            TorquePeakOptions o;
            o.coarse_samples = options_.samples;
            o.max_peaks = options_.max_peaks;
            o.with_gradient = gradient;
            const std::vector<TorquePeak> peaks =
                ClosedLoopTorquePeaks(plant, g, member.initial_deviation, options_.horizon_s, o);
            std::vector<Row> rows;  // p_k = log(|u_k| / u_max) - log(1 or s), largest first
            for (const TorquePeak& p : peaks) {
              if (!std::isfinite(p.torque_Nm) || !p.gradient.allFinite()) return fail();
              const double magnitude = std::max(std::abs(p.torque_Nm), 1e-12 * options_.max_torque_Nm);
              const double sign = p.torque_Nm >= 0.0 ? 1.0 : -1.0;
              Row r{std::log(scale * magnitude) - std::log(bound), Eigen::Matrix<double, 1, 9>::Zero()};
              if (gradient) {
                for (int j = 0; j < 8; ++j) r.second(j) = sign * p.gradient(j) / magnitude * variable_scale_(j);
                if (epigraph) r.second(8) = -1.0 / x[8];
              }
              rows.push_back(r);
            }
            if (options_.torque_constraint == TorqueConstraint::kAggregated) {
              // KS over the p_k: weights w_k = exp(rho (p_k - max p)) / sum,
              // gradient sum w_k dp_k; no peak: the row -1.
              Row ks{-1.0, Eigen::Matrix<double, 1, 9>::Zero()};
              if (!rows.empty()) {
                const double top = rows.front().first, rho = options_.aggregation_rho;
                double sum = 0.0;
                for (const Row& r : rows) sum += std::exp(rho * (r.first - top));
                ks.first = top + std::log(sum) / rho;
                for (const Row& r : rows) ks.second += std::exp(rho * (r.first - top)) / sum * r.second;
              }
              rows.assign(1, ks);
            }
            put_sorted(std::move(rows));  // already in order: |u| largest first
            for (; row < row_end; ++row) c[row] = -1.0;  // unused peak rows
            break;
          }
          // Torque samples: (+-u_i - U) / u_max <= 0 with U = u_max or s u_max.
          const TorqueSamples u =
              ClosedLoopTorque(plant, g, member.initial_deviation, options_.horizon_s, options_.samples, gradient);
          for (int i = 0; i < options_.samples; ++i) {
            if (!std::isfinite(u.torque_Nm[i]) || (gradient && !u.gradient[i].allFinite())) return fail();
          }
          for (int i = 0; i < options_.samples; ++i) {
            for (int sign : {1, -1}) {
              c[row] = std::min(1e3, scale * sign * u.torque_Nm[i] - bound);
              if (gradient) {
                for (int j = 0; j < 8; ++j)
                  jac[static_cast<size_t>(row) * n + j] = scale * sign * u.gradient[i](j) * variable_scale_(j);
                if (epigraph) jac[static_cast<size_t>(row) * n + 8] = -torque_margin_[mi] / weight;
              }
              ++row;
            }
          }
          break;
        }
      }
    }
  }
}

void GainFormulation::Constraints(const double* x, double* c, double* jac, FormulationWorkspace* w) const {
  Evaluate(x, jac != nullptr, w);
  std::copy(w->c.begin(), w->c.end(), c);
  if (jac) std::copy(w->jac.begin(), w->jac.end(), jac);
}

}  // namespace antenna
