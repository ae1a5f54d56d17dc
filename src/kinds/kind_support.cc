#include "kinds/kind_support.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "io/json_format.h"
#include "kinds/job_kind.h"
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

void SetTimeLimitEnding(const Problem& problem, const RunControl& control, JobOutcome* out) {
  out->success = false;
  out->termination = "time_limit";
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", control.time_limit_s());
  out->failure = std::string("the time limit was reached (--time-limit ") + limit + " s) before the " +
                 problem.kind() + " job finished";
}

void SetIntegrationEnding(const IntegrationResult& integration, const std::string& what, JobOutcome* out) {
  out->termination = ToString(integration.termination);
  if (!integration.completed()) {
    out->success = false;
    out->failure = what + " ended with " + out->termination + ": " + integration.message;
  }
}

nlohmann::json LoopMarginsJson(const LoopMargins& m) {
  nlohmann::json j;
  j["closed_loop_stable"] = m.closed_loop_stable;
  if (!m.closed_loop_stable) return j;
  const auto put = [&](const char* key, double value) {
    if (std::isfinite(value)) j[key] = value;
  };
  put("gain_margin", m.gain_margin);
  if (std::isfinite(m.gain_margin) && m.gain_margin > 0.0) j["gain_margin_dB"] = 20.0 * std::log10(m.gain_margin);
  put("phase_crossover_rad_s", m.phase_crossover_rad_s);
  put("phase_margin_deg", m.phase_margin_deg);
  put("gain_crossover_rad_s", m.gain_crossover_rad_s);
  put("delay_margin_s", m.delay_margin_s);
  put("delay_crossover_rad_s", m.delay_crossover_rad_s);
  put("stability_margin", m.stability_margin);
  put("stability_frequency_rad_s", m.stability_frequency_rad_s);
  put("disk_alpha", m.disk_alpha);
  put("disk_gain_margin", m.disk_gain_margin);
  if (std::isfinite(m.disk_gain_margin) && m.disk_gain_margin > 0.0) {
    j["disk_gain_margin_dB"] = 20.0 * std::log10(m.disk_gain_margin);
  }
  put("disk_phase_margin_deg", m.disk_phase_margin_deg);
  put("disk_frequency_rad_s", m.disk_frequency_rad_s);
  nlohmann::json gm = nlohmann::json::array(), pm = nlohmann::json::array();
  for (const auto& [w, v] : m.gain_margins) gm.push_back({{"omega_rad_s", w}, {"gain_margin", v}});
  for (const auto& [w, v] : m.phase_margins) pm.push_back({{"omega_rad_s", w}, {"phase_margin_deg", v}});
  j["phase_crossovers"] = gm;
  j["gain_crossovers"] = pm;
  return j;
}

std::string LoopResponseCsv(const std::vector<LoopFrequencyPoint>& points) {
  std::ostringstream os;
  os << "omega_rad_s,magnitude_dB,phase_deg,real,imag\n";
  for (const LoopFrequencyPoint& p : points) {
    const double mag = std::abs(p.value);
    os << CsvNumber(p.omega_rad_s) << "," << CsvNumber(mag > 0.0 ? 20.0 * std::log10(mag) : -400.0) << ","
       << CsvNumber(std::arg(p.value) * 180.0 / 3.141592653589793) << "," << CsvNumber(p.value.real()) << ","
       << CsvNumber(p.value.imag()) << "\n";
  }
  return os.str();
}

std::vector<PlotSpec> LoopPlots(const std::string& csv) {
  PlotSpec magnitude{"bode_magnitude", "loop at the motor input L(jw) = k^T (jwI - F)^-1 d: magnitude", "|L| [dB]",
                     {{2, 1.0, "|L(jw)|"}}, 1, "frequency [rad/s]"};
  PlotSpec phase{"bode_phase", "loop at the motor input: phase", "arg L [deg]", {{3, 1.0, "arg L(jw)"}}, 1,
                 "frequency [rad/s]"};
  PlotSpec nyquist{"nyquist", "Nyquist plot of L(jw), w > 0, around the critical point -1", "Im L",
                   {{5, 1.0, "L(jw)"}}, 4, "Re L"};
  nyquist.x_min = -3.0;
  nyquist.x_max = 2.0;
  nyquist.y_min = -2.5;
  nyquist.y_max = 2.5;
  for (PlotSpec* p : {&magnitude, &phase, &nyquist}) p->csv = csv;
  magnitude.log_x = phase.log_x = true;
  nyquist.parametric = true;
  return {magnitude, phase, nyquist};
}

namespace {
nlohmann::json RowsJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

nlohmann::json ControllerJson(const std::string& structure, const StateSpaceSystem& k) {
  std::string error;
  if (!k.IsValid(&error)) throw std::logic_error(error);  // no invented or non-finite value is written
  return {{"structure", structure}, {"states", k.states}, {"inputs", k.inputs}, {"outputs", k.outputs},
          {"A", RowsJson(k.a)},     {"B", RowsJson(k.b)},   {"C", RowsJson(k.c)},   {"D", RowsJson(k.d)}};
}

nlohmann::json StateFeedbackJson(const Vector8d& gains_si) {
  return ControllerJson("state_feedback", StateFeedbackController(gains_si));
}

}  // namespace antenna
