#include "robust/loop_margins.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "design/controller.h"
#include "linear/frequency_response.h"

namespace antenna {

bool LoopMarginOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (!(min_frequency_rad_s > 0.0) || !(max_frequency_rad_s > min_frequency_rad_s) ||
      !(max_frequency_rad_s <= kMaxLoopFrequencyRadS)) {
    return fail("frequencies: need 0 < min < max <= 1e8 rad/s");
  }
  if (points_per_decade < 10 || points_per_decade > 100000) return fail("points_per_decade: must be between 10 and 100000");
  return true;
}

namespace {

using Complex = std::complex<double>;

// Below this |L| a phase crossover is at a zero of L (an undamped mode the
// loop does not see: the collocated loop of the undamped 4-DOF model), where
// the phase is rounding: gain margins of 1e14 were found there. A gain
// margin above 120 dB is not stated.
constexpr double kSmallestLoopGain = 1e-6;

// L(s) of the loop broken at the motor, evaluated in Hessenberg form.
struct Loop {
  StateSpaceSystem system;
  FrequencyResponse response;
  explicit Loop(StateSpaceSystem l) : system(std::move(l)), response(system) {}
  Complex At(double w) const { return response.Scalar(w); }
};

// The root of g on [lo, hi] (g(lo), g(hi) of opposite signs), by bisection
// in log frequency.
double Bisect(const std::function<double(double)>& g, double lo, double hi) {
  double glo = g(lo);
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    const double gm = g(mid);
    if ((gm < 0.0) == (glo < 0.0)) {
      lo = mid;
      glo = gm;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(lo * hi);
}

// The minimum of h on [lo, hi] by golden-section search in log frequency.
double GoldenMinimum(const std::function<double(double)>& h, double lo, double hi) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = std::log(lo), b = std::log(hi);
  double c = b - r * (b - a), e = a + r * (b - a);
  double hc = h(std::exp(c)), he = h(std::exp(e));
  for (int i = 0; i < 200 && b - a > 1e-12; ++i) {
    if (hc < he) {
      b = e;
      e = c;
      he = hc;
      c = b - r * (b - a);
      hc = h(std::exp(c));
    } else {
      a = c;
      c = e;
      hc = he;
      e = a + r * (b - a);
      he = h(std::exp(e));
    }
  }
  return std::exp(0.5 * (a + b));
}

}  // namespace

Complex LoopTransfer(const DesignPlant& plant, const Vector8d& gains, double omega_rad_s) {
  const Loop loop(
      LoopAtInput(DesignPlantSystem(plant), StateFeedbackController(plant.normalization_kgm2 * gains)));
  return loop.At(omega_rad_s);
}

std::vector<LoopFrequencyPoint> LoopFrequencyResponse(const DesignPlant& plant, const Vector8d& gains,
                                                      const LoopMarginOptions& o, int points_per_decade) {
  return LoopFrequencyResponse(DesignPlantSystem(plant), StateFeedbackController(plant.normalization_kgm2 * gains),
                               o, points_per_decade);
}

LoopMargins ComputeLoopMargins(const DesignPlant& plant, const Vector8d& gains, const LoopMarginOptions& o) {
  return ComputeLoopMargins(DesignPlantSystem(plant), StateFeedbackController(plant.normalization_kgm2 * gains), o);
}

std::vector<LoopFrequencyPoint> LoopFrequencyResponse(const StateSpaceSystem& plant,
                                                      const StateSpaceSystem& controller,
                                                      const LoopMarginOptions& o, int points_per_decade) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  if (points_per_decade < 1 || points_per_decade > 10000) {
    throw std::invalid_argument("points_per_decade: must be between 1 and 10000");
  }
  const Loop loop(LoopAtInput(plant, controller));
  const double decades = std::log10(o.max_frequency_rad_s / o.min_frequency_rad_s);
  const int n = static_cast<int>(std::ceil(decades * points_per_decade)) + 1;
  std::vector<LoopFrequencyPoint> out(n);
  for (int i = 0; i < n; ++i) {
    out[i].omega_rad_s = o.min_frequency_rad_s * std::pow(10.0, decades * i / (n - 1));
    out[i].value = loop.At(out[i].omega_rad_s);
  }
  return out;
}

LoopMargins ComputeLoopMargins(const StateSpaceSystem& plant, const StateSpaceSystem& controller,
                               const LoopMarginOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument(error);
  LoopMargins m;
  const Eigen::MatrixXd closed = Feedback(plant, controller).a;
  m.closed_loop_stable = closed.size() == 0 || Eigen::EigenSolver<Eigen::MatrixXd>(closed, false)
                                                       .eigenvalues()
                                                       .real()
                                                       .maxCoeff() < 0.0;
  if (!m.closed_loop_stable) return m;
  const Loop loop(LoopAtInput(plant, controller));
  // Undamped open-loop poles on the grid's range: |L| is infinite there.
  std::vector<double> poles;
  double fastest = 0.0;  // the loop's largest natural frequency |lambda| [rad/s]
  if (loop.system.num_states() > 0) {
    const Eigen::EigenSolver<Eigen::MatrixXd> open(loop.system.a, false);
    for (Eigen::Index i = 0; i < open.eigenvalues().size(); ++i) {
      const Complex l = open.eigenvalues()(i);
      fastest = std::max(fastest, std::abs(l));
      if (l.imag() > 0.0 && std::abs(l.real()) <= 1e-9 * std::abs(l)) poles.push_back(l.imag());
    }
  }
  // The grid covers the whole plant and controller: up to 10 times the
  // fastest mode (an FE mast has modes to 12,000 rad/s, far above the
  // default end), at most kMaxLoopFrequencyRadS.
  const double highest = std::min(kMaxLoopFrequencyRadS, std::max(o.max_frequency_rad_s, 10.0 * fastest));
  const auto holds_pole = [&](double lo, double hi) {
    return std::any_of(poles.begin(), poles.end(), [&](double p) { return p >= lo && p <= hi; });
  };

  const double decades = std::log10(highest / o.min_frequency_rad_s);
  const int n = std::max(2, static_cast<int>(std::ceil(decades * o.points_per_decade)) + 1);
  std::vector<double> w(n);
  std::vector<Complex> l(n);
  for (int i = 0; i < n; ++i) {
    w[i] = o.min_frequency_rad_s * std::pow(10.0, decades * i / (n - 1));
    l[i] = loop.At(w[i]);
  }
  const auto im = [&](double x) { return loop.At(x).imag(); };
  const auto mag1 = [&](double x) { return std::abs(loop.At(x)) - 1.0; };
  for (int i = 0; i + 1 < n; ++i) {
    if (holds_pole(w[i], w[i + 1])) continue;
    // Phase crossover: L crosses the negative real axis.
    if ((l[i].imag() < 0.0) != (l[i + 1].imag() < 0.0) && (l[i].real() < 0.0 || l[i + 1].real() < 0.0)) {
      const double x = Bisect(im, w[i], w[i + 1]);
      const Complex lx = loop.At(x);
      if (lx.real() < 0.0 && std::abs(lx) >= kSmallestLoopGain) m.gain_margins.emplace_back(x, 1.0 / std::abs(lx));
    }
    // Gain crossover: |L| = 1.
    if ((std::abs(l[i]) < 1.0) != (std::abs(l[i + 1]) < 1.0)) {
      const double x = Bisect(mag1, w[i], w[i + 1]);
      double pm = 180.0 + std::arg(loop.At(x)) * 180.0 / 3.141592653589793;  // (0, 360]
      if (pm > 180.0) pm -= 360.0;
      m.phase_margins.emplace_back(x, pm);
    }
  }
  for (const auto& [x, gm] : m.gain_margins) {
    if (std::abs(std::log(gm)) < std::abs(std::log(m.gain_margin))) {
      m.gain_margin = gm;
      m.phase_crossover_rad_s = x;
    }
  }
  for (const auto& [x, pm] : m.phase_margins) {
    if (std::abs(pm) < std::abs(m.phase_margin_deg)) {
      m.phase_margin_deg = pm;
      m.gain_crossover_rad_s = x;
    }
    // A delay adds the lag w tau: it reaches -1 at this crossover after
    // PM (PM > 0) or PM + 360 deg (PM <= 0, a stable loop that crosses
    // with negative phase margin).
    const double lag_deg = pm > 0.0 ? pm : pm + 360.0;
    const double dm = lag_deg * 3.141592653589793 / 180.0 / x;
    if (dm < m.delay_margin_s) {
      m.delay_margin_s = dm;
      m.delay_crossover_rad_s = x;
    }
  }
  // The stability margin and the disk margin: extrema on the grid, refined
  // on the neighbouring interval.
  const auto distance = [&](double x) { return std::abs(1.0 + loop.At(x)); };
  const auto minus_disk = [&](double x) { return -std::abs(1.0 / (1.0 + loop.At(x)) - 0.5); };
  int i_min = 0, i_disk = 0;
  for (int i = 1; i < n; ++i) {
    if (std::abs(1.0 + l[i]) < std::abs(1.0 + l[i_min])) i_min = i;
    if (std::abs(1.0 / (1.0 + l[i]) - 0.5) > std::abs(1.0 / (1.0 + l[i_disk]) - 0.5)) i_disk = i;
  }
  const auto refine = [&](const std::function<double(double)>& h, int i) {
    const double lo = w[std::max(0, i - 1)], hi = w[std::min(n - 1, i + 1)];
    const double x = GoldenMinimum(h, lo, hi);
    return h(x) < h(w[i]) ? x : w[i];
  };
  m.stability_frequency_rad_s = refine(distance, i_min);
  m.stability_margin = distance(m.stability_frequency_rad_s);
  m.disk_frequency_rad_s = refine(minus_disk, i_disk);
  m.disk_alpha = -1.0 / minus_disk(m.disk_frequency_rad_s);
  if (m.disk_alpha < 2.0) {
    m.disk_gain_margin = (1.0 + 0.5 * m.disk_alpha) / (1.0 - 0.5 * m.disk_alpha);
  } else {
    m.disk_gain_margin = LoopMargins::kInf;
  }
  m.disk_phase_margin_deg = 2.0 * std::atan(0.5 * m.disk_alpha) * 180.0 / 3.141592653589793;
  return m;
}

}  // namespace antenna
