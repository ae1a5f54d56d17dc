#include "design/eigop.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace antenna {

const char* ToString(EigopTermination t) {
  switch (t) {
    case EigopTermination::kConverged: return "converged";
    case EigopTermination::kSingularSensitivity: return "singular_sensitivity";
    case EigopTermination::kLostMode: return "lost_mode";
    case EigopTermination::kNoConvergence: return "no_convergence";
  }
  return "unknown";
}

bool EigopOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (modes.empty()) return fail("modes: at least one mode needs a target");
  if (damping_ratios.size() != modes.size()) return fail("damping_ratio: one damping ratio per mode");
  for (size_t i = 0; i < modes.size(); ++i) {
    if (modes[i] < 0 || modes[i] > 3) return fail("modes: modes are numbered 1 to 4");
    for (size_t j = 0; j < i; ++j) {
      if (modes[j] == modes[i]) return fail("modes: mode " + std::to_string(modes[i] + 1) + " is listed twice");
    }
  }
  for (double b : damping_ratios)
    if (!(b > 0.0 && b < 1.0)) return fail("damping_ratio: a target damping ratio must be in (0, 1)");
  if (homotopy_steps < 1 || homotopy_steps > kMaxHomotopySteps) return fail("homotopy_steps: must be between 1 and 1000");
  if (max_inner_iterations < 1 || max_inner_iterations > kMaxInnerIterations) {
    return fail("max_inner_iterations: must be between 1 and 1000");
  }
  if (!(tolerance > 0.0 && tolerance <= 0.1)) return fail("tolerance: must be in (0, 0.1]");
  if (!(weights.array() > 0.0).all() || !(weights.array() <= 1e12).all()) {
    return fail("weights: each must be in (0, 1e12]");
  }
  if (!initial_gains.allFinite() || initial_gains.cwiseAbs().maxCoeff() > kMaxGainReportUnits) {
    return fail("initial_gains: each must be finite with |g| <= 10 (report units)");
  }
  if (!(min_rcond > 0.0)) return fail("min_rcond: must be positive");
  return true;
}

namespace {

// Continuity: the assignment of candidates to the previous eigenvalues with
// the least total distance (all permutations: at most 4! of them).
bool Track(const ModalAnalysis& a, const std::vector<std::complex<double>>& previous,
           std::vector<int>* assignment) {
  std::vector<int> cand = OscillatoryByFrequency(a);
  if (cand.size() < previous.size()) return false;
  std::sort(cand.begin(), cand.end());
  double best = 1e300;
  std::vector<int> best_pick;
  // Choose |previous| of the candidates in every order.
  std::vector<int> perm(cand.size());
  std::iota(perm.begin(), perm.end(), 0);
  do {
    double d = 0.0;
    for (size_t i = 0; i < previous.size(); ++i) d += std::abs(a.eigenvalues(cand[perm[i]]) - previous[i]);
    if (d < best) {
      best = d;
      best_pick.assign(perm.begin(), perm.begin() + previous.size());
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  assignment->clear();
  for (int p : best_pick) assignment->push_back(cand[p]);
  return true;
}

}  // namespace

EigopSummary DesignEigop(const DesignPlant& plant, const EigopOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  EigopSummary s;
  Vector8d g = o.initial_gains;
  s.gains = g;

  // lambda_k,0: the initial displacement gains alone (the listing's EIGENVALUES0).
  Vector8d g0 = g;
  g0.tail<4>().setZero();
  const ModalAnalysis base = AnalyzeModes(plant.A(), plant.ClosedLoopB(g0));
  ++s.eigen_evaluations;
  std::vector<int> base_idx = OscillatoryByFrequency(base);
  if (base_idx.size() < 4) {
    s.termination = EigopTermination::kLostMode;
    s.message = "with the initial displacement gains only, " + std::to_string(base_idx.size()) +
                " modes oscillate: a rigid-body mode remains (set g3 != 0, eq. 5.67)";
    return s;
  }
  std::vector<std::complex<double>> tracked;  // the tracked modes, in `o.modes` order
  std::vector<double> omega0;
  for (int m : o.modes) {
    tracked.push_back(base.eigenvalues(base_idx[m]));
    omega0.push_back(base.eigenvalues(base_idx[m]).imag());
  }
  const int n_modes = static_cast<int>(o.modes.size());
  const int n_targets = n_modes * (o.target_frequencies ? 2 : 1);

  std::vector<int> assign;
  for (int step = 1; step <= o.homotopy_steps; ++step) {
    const double alpha = static_cast<double>(step) / o.homotopy_steps;
    Eigen::VectorXd target(n_targets);
    for (int k = 0; k < n_modes; ++k) {
      const double beta = alpha * o.damping_ratios[k];  // (5.65)
      if (o.target_frequencies) {
        target(k) = omega0[k] * std::sqrt(1.0 - beta * beta);  // (5.66)
        target(n_modes + k) = beta;
      } else {
        target(k) = beta;
      }
    }
    EigopStep record;
    record.alpha = alpha;
    for (int it = 0;; ++it) {
      const ClosedLoopEigen ce = ClosedLoopEigenSensitivities(plant, g);
      ++s.eigen_evaluations;
      if (!Track(ce.analysis, tracked, &assign)) {
        s.termination = EigopTermination::kLostMode;
        s.message = "a tracked mode stopped oscillating at homotopy step " + std::to_string(step);
        s.gains = g;
        record.gains = g;
        s.history.push_back(record);
        return s;
      }
      Eigen::VectorXd gamma(n_targets);
      Eigen::MatrixXd sens(n_targets, 8);
      for (int k = 0; k < n_modes; ++k) {
        const std::complex<double> l = ce.analysis.eigenvalues(assign[k]);
        tracked[k] = l;
        const Eigen::Matrix<std::complex<double>, 1, 8> dl = ce.gradients.row(assign[k]);
        const double beta = DampingRatio(l);
        if (o.target_frequencies) {
          gamma(k) = l.imag();
          gamma(n_modes + k) = beta;
          sens.row(k) = OmegaGradient(dl);
          sens.row(n_modes + k) = DampingRatioGradient(l, dl);
        } else {
          gamma(k) = beta;
          sens.row(k) = DampingRatioGradient(l, dl);
        }
      }
      const Eigen::VectorXd dgamma = target - gamma;
      record.error = dgamma.cwiseAbs().sum() / target.cwiseAbs().sum();
      s.target.assign(target.data(), target.data() + n_targets);
      s.achieved.assign(gamma.data(), gamma.data() + n_targets);
      s.eigenvalues = tracked;
      if (record.error < o.tolerance) break;
      if (it >= o.max_inner_iterations) {
        s.termination = EigopTermination::kNoConvergence;
        s.message = "homotopy step " + std::to_string(step) + " did not converge in " +
                    std::to_string(o.max_inner_iterations) + " iterations (relative error " +
                    std::to_string(record.error) + "); try more steps";
        s.gains = g;
        record.gains = g;
        s.history.push_back(record);
        return s;
      }
      // (5.23)-(5.24) with W = diag(weights).
      const Eigen::VectorXd w_inv = o.weights.cwiseInverse();
      const Eigen::MatrixXd sw = sens * w_inv.asDiagonal();
      const Eigen::MatrixXd normal = sw * sens.transpose();
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(normal);
      if (lu.rcond() < o.min_rcond || !lu.isInvertible()) {
        s.termination = EigopTermination::kSingularSensitivity;
        s.message = "S W^-1 S^T is singular at homotopy step " + std::to_string(step) +
                    " (reciprocal condition " + std::to_string(lu.rcond()) + ")";
        s.gains = g;
        record.gains = g;
        s.history.push_back(record);
        return s;
      }
      g += sw.transpose() * lu.solve(dgamma);
      ++record.iterations;
      ++s.iterations;
    }
    record.gains = g;
    s.history.push_back(record);
  }
  s.termination = EigopTermination::kConverged;
  s.message = "all " + std::to_string(o.homotopy_steps) + " homotopy steps converged in " +
              std::to_string(s.iterations) + " iterations";
  s.gains = g;
  return s;
}

std::string EigopSummary::BriefReport() const {
  std::ostringstream os;
  os << "EIGOP: " << ToString(termination) << ": " << message << "; " << eigen_evaluations
     << " eigenproblems.\n  iterations per step:";
  for (const EigopStep& st : history) os << " " << st.iterations;
  os << "\n  gains (report units):";
  for (int i = 0; i < 8; ++i) os << " " << gains(i);
  return os.str();
}

}  // namespace antenna
