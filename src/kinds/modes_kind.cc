#include "kinds/modes_kind.h"

#include <numbers>
#include <sstream>

#include "io/json_format.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json Summary(const ModesJobResult& r) {
  json j;
  j["variant"] = ToString(r.variant);
  j["pitch_angle_rad"] = r.system.pitch_angle_rad;
  j["system"]["mass_kgm2"] = MatrixJson(r.system.mass);
  j["system"]["stiffness_Nm_per_rad"] = MatrixJson(r.system.stiffness);
  j["system"]["damping_Nms_per_rad"] = MatrixJson(r.system.damping);
  j["system"]["input"] = {r.system.input(0), r.system.input(1), r.system.input(2), r.system.input(3)};
  const ModalAnalysis& a = r.analysis;
  json eig = json::array();
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) eig.push_back(ComplexJson(a.eigenvalues(k)));
  j["eigenvalues"] = eig;
  j["eigenvalue_real_part_sum"] = a.real_part_sum;
  json modes = json::array();
  for (const Mode& m : a.modes) {
    json shape = json::array();
    for (Eigen::Index i = 0; i < m.shape.size(); ++i) shape.push_back(ComplexJson(m.shape(i)));
    // The whole right eigenvector (displacements, then velocities) scaled
    // as the report's EIGEN output is: its largest-modulus component 1.
    const Eigen::VectorXcd phi = a.right.col(m.index);
    Eigen::Index peak = 0;
    phi.cwiseAbs().maxCoeff(&peak);
    json vector = json::array();
    for (Eigen::Index i = 0; i < phi.size(); ++i) vector.push_back(ComplexJson(phi(i) / phi(peak)));
    modes.push_back({{"kind", ToString(m.kind)},
                     {"eigenvector", vector},
                     {"omega_rad_s", m.omega_rad_s},
                     {"frequency_hz", m.omega_rad_s / (2.0 * std::numbers::pi)},
                     {"natural_frequency_rad_s", m.natural_frequency_rad_s},
                     {"damping_ratio", m.damping_ratio},
                     {"eigenvalue", ComplexJson(m.eigenvalue)},
                     {"eigenvalues",
                      {ComplexJson(a.eigenvalues(m.index)), ComplexJson(a.eigenvalues(m.partner_index))}},
                     {"left_vector_normalized", static_cast<bool>(a.normalized[m.index])},
                     {"shape", shape}});
  }
  j["modes"] = modes;
  return j;
}

std::string EigenvaluesCsv(const ModesJobResult& r) {
  const ModalAnalysis& a = r.analysis;
  std::vector<int> mode_of(a.eigenvalues.size(), -1);
  for (size_t m = 0; m < a.modes.size(); ++m) {
    mode_of[a.modes[m].index] = static_cast<int>(m) + 1;
    mode_of[a.modes[m].partner_index] = static_cast<int>(m) + 1;
  }
  std::ostringstream os;
  os << "index,real_per_s,imag_rad_s,mode,mode_kind,omega_rad_s,damping_ratio\n";
  for (Eigen::Index k = 0; k < a.eigenvalues.size(); ++k) {
    const int m = mode_of[k];
    os << k << "," << CsvNumber(a.eigenvalues(k).real()) << "," << CsvNumber(a.eigenvalues(k).imag()) << "," << m
       << ",";
    if (m > 0) {
      const Mode& mode = a.modes[m - 1];
      os << ToString(mode.kind) << "," << CsvNumber(mode.omega_rad_s) << "," << CsvNumber(mode.damping_ratio);
    } else {
      os << ",,";
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace

ModesKind::Input ModesKind::Read(YamlMap& top) {
  Input in;
  if (auto modes = top.OptionalMap("modes")) {
    in.pitch_angle_rad = ReadAngleDeg(*modes, "pitch_angle_deg", 90.0);
    modes->RejectUnknownKeys();
  }
  Validate(in, top);
  return in;
}

JobOutcome ModesKind::Run(const Problem& problem, const Input& input, const RunControl&) {
  const AntennaModel model = MakeModel(problem, input.pitch_angle_rad);
  ModesJobResult r;
  try {
    r = RunModesJob(model, input.pitch_angle_rad, input.eigen);
  } catch (const std::invalid_argument& e) {
    throw JobInputError("model", std::string("the eigenanalysis cannot use this model: ") + e.what());
  }
  JobOutcome out;
  out.summary = Summary(r);
  out.tables.emplace_back("eigenvalues.csv", EigenvaluesCsv(r));
  return out;
}

}  // namespace antenna
