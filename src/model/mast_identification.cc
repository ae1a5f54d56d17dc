// The only translation unit of the model that includes Ceres.
#include "model/mast_identification.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <mutex>
#include <cmath>
#include <sstream>

#include "model/antenna_model.h"

namespace antenna {
namespace {

// Natural frequencies, crossover point and first-mode angle ratio of the
// two-link mast, for any scalar type (Ceres Jets for the Jacobian).
template <typename T>
struct MastModes {
  T omega1, omega2, crossover, mode1_ratio;
};

template <typename T>
MastModes<T> ComputeMastModes(const MastModelData& d, const T& lambda1,
                              const T& lambda2, const T& ratio) {
  using std::sqrt;
  ModelGeometry<T> g;
  g.link1_length_m = ratio * d.length_m / (ratio + 1.0);  // (2.24)
  g.link2_length_m = T(d.length_m) / (ratio + 1.0);
  g.tip_offset_m = T(d.tip_offset_m);
  g.boom_length_m = T(0.0);
  g.dish_arm_length_m = T(0.0);
  const Eigen::Matrix<T, 2, 2> m =
      MastMassMatrix(g, d.mass_per_length_kg_per_m, d.tip_mass_kg).template topLeftCorner<2, 2>();
  const Eigen::Matrix<T, 2, 2> k =
      SpringStiffness(lambda1, lambda2, T(0.0), T(0.0)).template topLeftCorner<2, 2>();
  // det(K - w^2 M) = a w^4 - b w^2 + c (2.37), a = det M = 4AB - C^2.
  const T a = m(0, 0) * m(1, 1) - m(0, 1) * m(0, 1);
  const T b = m(0, 0) * k(1, 1) + m(1, 1) * k(0, 0) - 2.0 * m(0, 1) * k(0, 1);
  const T c = k(0, 0) * k(1, 1) - k(0, 1) * k(0, 1);
  const T root = sqrt(b * b - 4.0 * a * c);
  const T w1sq = (b - root) / (2.0 * a), w2sq = (b + root) / (2.0 * a);
  // th1/th2 from the first row of (K - w^2 M) th = 0 (2.40).
  auto ratio_at = [&](const T& wsq) {
    return -(k(0, 1) - wsq * m(0, 1)) / (k(0, 0) - wsq * m(0, 0));
  };
  const T r2 = ratio_at(w2sq);
  // Zero of L1 th1 + (x - L1) th2 (2.39): x = L1 (1 - th1/th2).
  MastModes<T> out;
  out.omega1 = sqrt(w1sq);
  out.omega2 = sqrt(w2sq);
  out.crossover = g.link1_length_m * (1.0 - r2) / d.length_m;
  out.mode1_ratio = ratio_at(w1sq);
  return out;
}

// Parameters are normalised as (2.29): Lambda = lambda / (m L^3), and R.
struct IdentificationCost {
  MastModelData mast;
  MastIdentificationTargets targets;
  double normalization;

  template <typename T>
  bool operator()(const T* const p, T* residuals) const {
    const MastModes<T> modes =
        ComputeMastModes(mast, p[0] * normalization, p[1] * normalization, p[2]);
    residuals[0] = modes.omega1 / targets.omega1_rad_s - 1.0;
    residuals[1] = modes.omega2 / targets.omega2_rad_s - 1.0;
    residuals[2] = modes.crossover - targets.crossover_x_over_L;
    // Outside the physical region (degenerate geometry) the frequencies are
    // not finite: reject the step instead of letting Ceres see NaN.
    using std::isfinite;
    for (int i = 0; i < 3; ++i)
      if (!isfinite(residuals[i])) return false;
    return true;
  }
};

// Lower bounds of the search: stiffness > 0 and R > 0, kept off zero where
// the two-link geometry degenerates (1e-3 is a link 1000 times shorter).
constexpr double kMinNormalizedStiffness = 1e-9;
constexpr double kMinLengthRatio = 1e-3;

double Normalization(const MastModelData& d) {
  return d.mass_per_length_kg_per_m * std::pow(d.length_m, 3);
}

bool SameRoot(const MastRoot& a, const MastRoot& b, double tol) {
  auto close = [tol](double x, double y) {
    return std::abs(x - y) <= tol * std::max(std::abs(x), std::abs(y));
  };
  return close(a.lambda1_Nm_per_rad, b.lambda1_Nm_per_rad) &&
         close(a.lambda2_Nm_per_rad, b.lambda2_Nm_per_rad) &&
         close(a.length_ratio, b.length_ratio);
}

}  // namespace

bool MastIdentificationOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (initial_length_ratios.empty()) return fail("length_ratios: must not be empty");
  if (initial_stiffnesses_Nm_per_rad.empty()) return fail("stiffnesses_Nm_per_rad: must not be empty");
  if (initial_length_ratios.size() * initial_stiffnesses_Nm_per_rad.size() > kMaxStarts) {
    return fail("length_ratios: at most 10000 starts (length ratios x stiffnesses)");
  }
  for (double r : initial_length_ratios)
    if (!(r >= 1e-3 && r <= 1e3)) return fail("length_ratios: each must be in [1e-3, 1e3]");
  for (double s : initial_stiffnesses_Nm_per_rad)
    if (!(s >= 1.0 && s <= 1e12)) return fail("stiffnesses_Nm_per_rad: each must be in [1, 1e12] Nm/rad");
  if (max_iterations < 1 || max_iterations > kMaxIterations) {
    return fail("max_iterations: must be between 1 and 10000");
  }
  if (!(root_residual_tolerance > 0.0)) return fail("root_residual_tolerance: must be positive");
  if (!(distinct_relative_tolerance > 0.0)) return fail("distinct_relative_tolerance: must be positive");
  return true;
}

Eigen::Vector3d IdentificationResiduals(const MastModelData& mast,
                                        const MastIdentificationTargets& targets,
                                        double lambda1, double lambda2,
                                        double ratio) {
  const double n = Normalization(mast);
  const IdentificationCost cost{mast, targets, n};
  const double p[3] = {lambda1 / n, lambda2 / n, ratio};
  Eigen::Vector3d r;
  cost(p, r.data());
  return r;
}

MastIdentificationSummary IdentifyMast(const MastModelData& mast,
                                       const MastIdentificationTargets& targets,
                                       const MastIdentificationOptions& options) {
  MastIdentificationSummary summary;
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const double n = Normalization(mast);

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = 1e-16;
  solver_options.parameter_tolerance = 1e-16;
  solver_options.gradient_tolerance = 1e-20;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  // Ceres reports a start that wanders into an invalid region ("Error in
  // evaluating the ResidualBlock") through glog on stderr; such a start is
  // simply not a root here, and the tool alone speaks to the user.
  static std::once_flag quiet;
  std::call_once(quiet, [] { FLAGS_minloglevel = google::GLOG_FATAL; });
  bool timed_out = false;

  for (double r0 : options.initial_length_ratios) {
    for (double s1 : options.initial_stiffnesses_Nm_per_rad) {
      for (double s2 : options.initial_stiffnesses_Nm_per_rad) {
        if (options.control && options.control->TimeUp()) {
          timed_out = true;
          break;
        }
        if (options.control && std::isfinite(options.control->RemainingS())) {
          solver_options.max_solver_time_in_seconds = std::max(1e-3, options.control->RemainingS());
        }
        double p[3] = {s1 / n, s2 / n, r0};
        ceres::Problem problem;
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<IdentificationCost, 3, 3>(
                new IdentificationCost{mast, targets, n}),
            nullptr, p);
        // Physics: positive stiffnesses and a positive length ratio.
        problem.SetParameterLowerBound(p, 0, kMinNormalizedStiffness);
        problem.SetParameterLowerBound(p, 1, kMinNormalizedStiffness);
        problem.SetParameterLowerBound(p, 2, kMinLengthRatio);
        ceres::Solver::Summary ceres_summary;
        ceres::Solve(solver_options, &problem, &ceres_summary);
        ++summary.starts;
        summary.total_iterations += static_cast<int>(ceres_summary.iterations.size());

        MastRoot root;
        root.lambda1_Nm_per_rad = p[0] * n;
        root.lambda2_Nm_per_rad = p[1] * n;
        root.length_ratio = p[2];
        root.residuals = IdentificationResiduals(mast, targets, root.lambda1_Nm_per_rad,
                                                 root.lambda2_Nm_per_rad, root.length_ratio);
        root.residual = root.residuals.cwiseAbs().maxCoeff();
        if (!(root.residual < options.root_residual_tolerance)) continue;
        ++summary.converged_starts;
        root.mode1_angle_ratio =
            ComputeMastModes(mast, root.lambda1_Nm_per_rad, root.lambda2_Nm_per_rad,
                             root.length_ratio).mode1_ratio;
        // Joint deflection over tip deflection in mode 1:
        // L1 th1 / (L1 th1 + L2 th2) = R r / (R r + 1), r = th1/th2.
        const double rr = root.length_ratio * root.mode1_angle_ratio;
        root.joint_x_over_L = root.length_ratio / (root.length_ratio + 1.0);
        root.mode1_joint_deflection = rr / (rr + 1.0);
        auto same = std::find_if(summary.roots.begin(), summary.roots.end(),
                                 [&](const MastRoot& r) {
                                   return SameRoot(r, root, options.distinct_relative_tolerance);
                                 });
        if (same == summary.roots.end()) {
          root.starts = 1;
          summary.roots.push_back(root);
        } else {
          ++same->starts;
          if (root.residual < same->residual) {
            const int starts = same->starts;
            *same = root;
            same->starts = starts;
          }
        }
      }
    }
  }
  std::sort(summary.roots.begin(), summary.roots.end(),
            [](const MastRoot& a, const MastRoot& b) { return a.length_ratio < b.length_ratio; });
  if (timed_out) {
    summary.termination = IdentificationTermination::kTimeLimit;
    summary.message = "the time limit was reached after " + std::to_string(summary.starts) + " of " +
                      std::to_string(options.initial_length_ratios.size() * options.initial_stiffnesses_Nm_per_rad.size() *
                                     options.initial_stiffnesses_Nm_per_rad.size()) +
                      " starts";
    summary.selection_reason = "not selected: the search was not finished";
    return summary;
  }

  if (summary.roots.empty()) {
    summary.termination = IdentificationTermination::kNoRoot;
    summary.message = "no start reached the residual tolerance";
    summary.selection_reason = "no root to select";
    return summary;
  }
  summary.termination = IdentificationTermination::kConverged;
  summary.message = std::to_string(summary.roots.size()) + " distinct root(s) from " +
                    std::to_string(summary.converged_starts) + " of " +
                    std::to_string(summary.starts) + " starts";
  int best = -1;
  if (options.reference_mode1_shape) {
    // The root whose first mode looks most like the cantilever's first mode
    // at the joint (Fig. 2.11): the three equations only match frequencies
    // and the second mode's crossover.
    for (int i = 0; i < static_cast<int>(summary.roots.size()); ++i) {
      MastRoot& r = summary.roots[i];
      r.mode1_shape_mismatch = std::abs(
          r.mode1_joint_deflection - options.reference_mode1_shape(r.joint_x_over_L));
      if (best < 0 || r.mode1_shape_mismatch < summary.roots[best].mode1_shape_mismatch) best = i;
    }
    summary.selection_reason =
        "its first mode matches the cantilever's first mode best at the link joint "
        "(joint/tip deflection)";
  } else {
    for (int i = 0; i < static_cast<int>(summary.roots.size()); ++i) {
      if (best < 0 || summary.roots[i].starts > summary.roots[best].starts) best = i;
    }
    summary.selection_reason = "no reference mode shape given: the root reached from most starts";
  }
  summary.selected = best;
  return summary;
}

std::string MastIdentificationSummary::BriefReport() const {
  std::ostringstream os;
  os << "Mast identification: " << message << ".";
  for (size_t i = 0; i < roots.size(); ++i) {
    const MastRoot& r = roots[i];
    os << "\n  root " << i << ": lambda1 = " << r.lambda1_Nm_per_rad
       << " Nm/rad, lambda2 = " << r.lambda2_Nm_per_rad << " Nm/rad, R = " << r.length_ratio
       << ", max residual " << r.residual << ", " << r.starts << " start(s)"
       << (static_cast<int>(i) == selected ? "  [selected]" : "");
  }
  os << "\n  selection: " << selection_reason;
  return os.str();
}

}  // namespace antenna
