#include "jobs/fe_modes_job.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "linear/linearization.h"

namespace antenna {
namespace {

std::string ShortNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

Eigen::VectorXcd SortedByModulus(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](const auto& x, const auto& y) {
    const double ax = std::abs(x), ay = std::abs(y);
    if (std::abs(ax - ay) > 1e-12 * std::max(1.0, std::max(ax, ay))) return ax < ay;
    return x.imag() < y.imag();
  });
  Eigen::VectorXcd out(v.size());
  for (size_t i = 0; i < s.size(); ++i) out(static_cast<Eigen::Index>(i)) = s[i];
  return out;
}

// The largest distance from each of the first `count` eigenvalues of `a` to
// the nearest of `b` (both sorted by modulus).
double LargestChange(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b, int count) {
  double worst = 0.0;
  for (int i = 0; i < count && i < a.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < b.size(); ++j) nearest = std::min(nearest, std::abs(a(i) - b(j)));
    worst = std::max(worst, nearest);
  }
  return worst;
}

void CantileverCheck(const FeModesJobInput& in, FeModesJobResult* r) {
  const MastDataParameters data;
  const MastIdealization mast = IdealizeMast(data);
  const std::vector<TipCase> analytic = TipCases(data, mast);
  for (const TipCase& c : analytic) {
    const CantileverBeam beam1{data.length_m, data.bending_stiffness_Nm2, mast.mass_per_length_mode1, c.tip};
    const CantileverBeam beam2{data.length_m, data.bending_stiffness_Nm2, mast.mass_per_length_mode2, c.tip};
    FeTipCase row;
    row.tip = c.tip;
    row.analytic_omega1_rad_s = c.omega1_rad_s;
    row.analytic_omega2_rad_s = c.omega2_rad_s;
    row.omega1_rad_s = SolveFeCantilever(beam1, in.elements, 2).omega_rad_s[0];
    const FeCantileverModes fe2 = SolveFeCantilever(beam2, in.elements, 2);
    row.omega2_rad_s = fe2.omega_rad_s[1];
    row.crossover_x_over_L = fe2.crossover_x_over_L;
    row.analytic_crossover_x_over_L = CrossoverPoint(beam2, c.omega2_rad_s);
    r->cantilever.push_back(row);
  }
  const TipCase& both = analytic.back();
  const CantileverBeam beam1{data.length_m, data.bending_stiffness_Nm2, mast.mass_per_length_mode1, both.tip};
  const CantileverBeam beam2{data.length_m, data.bending_stiffness_Nm2, mast.mass_per_length_mode2, both.tip};
  for (int n = 2; n <= 256; n *= 2) {
    FeConvergenceRow row;
    row.elements = n;
    row.omega1_relative_error = SolveFeCantilever(beam1, n, 2).omega_rad_s[0] / both.omega1_rad_s - 1.0;
    row.omega2_relative_error = SolveFeCantilever(beam2, n, 2).omega_rad_s[1] / both.omega2_rad_s - 1.0;
    r->convergence.push_back(row);
  }
}

}  // namespace

bool FeModesJobInput::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(std::abs(pitch_angle_rad) <= kMaxPitchAngleDeg * std::numbers::pi / 180.0))
    return fail("fe_modes.pitch_angle_deg: must be within +-" + std::to_string(static_cast<int>(kMaxPitchAngleDeg)));
  if (elements < 1 || elements > kMaxFeJobElements)
    return fail("fe_modes.mesh.elements: must be between 1 and " + std::to_string(kMaxFeJobElements));
  if (!(std::isfinite(bending_stiffness_Nm2) && bending_stiffness_Nm2 > 0.0))
    return fail("fe_modes.mesh.bending_stiffness_Nm2: must be positive");
  if (mass_per_length_kg_per_m && !(std::isfinite(*mass_per_length_kg_per_m) && *mass_per_length_kg_per_m > 0.0))
    return fail("fe_modes.mesh.mass_per_length_kg_per_m: must be positive");
  if (modes < 4 || modes > kMaxSparseModes)
    return fail("fe_modes.modes: must be between 4 (the 4-DOF model's modes) and " +
                std::to_string(kMaxSparseModes));
  if (convergence_modes < 1 || convergence_modes > kMaxSparseModes)
    return fail("fe_modes.convergence_modes: must be between 1 and " + std::to_string(kMaxSparseModes));
  const long coordinates = 2L * elements + 2;
  if (modes + convergence_modes >= coordinates)
    return fail("fe_modes.modes: modes + convergence_modes = " + std::to_string(modes + convergence_modes) +
                " but the model on " + std::to_string(elements) + " elements has " + std::to_string(coordinates) +
                " coordinates (at most " + std::to_string(coordinates - 1) + ")");
  SparseModesOptions e = eigen;
  e.modes = modes + convergence_modes;
  std::string sub;
  if (e.modes <= kMaxSparseModes && !e.IsValid(&sub)) return fail("fe_modes." + sub);
  if (!(structural_damping_ratio >= 0.0 && structural_damping_ratio <= 0.2))
    return fail("fe_modes.structural_damping_ratio: must be between 0 and 0.2");
  if (controllers.size() > static_cast<size_t>(kMaxFeControllers))
    return fail("fe_modes.controllers: at most " + std::to_string(kMaxFeControllers));
  for (size_t i = 0; i < controllers.size(); ++i) {
    const FeController& c = controllers[i];
    if (c.name.empty() || c.name.size() > 100)
      return fail("fe_modes.controllers[" + std::to_string(i) + "].name: 1 to 100 characters");
    for (size_t j = 0; j < i; ++j)
      if (controllers[j].name == c.name)
        return fail("fe_modes.controllers[" + std::to_string(i) + "].name: \"" + c.name + "\" is used twice");
    if (!c.gains.allFinite()) return fail("fe_modes.controllers[" + std::to_string(i) + "].values: must be finite");
  }
  return true;
}

FeModesJobResult RunFeModesJob(const SystemParameters& p, const FeModesJobInput& in) {
  std::string error;
  if (!in.IsValid(&error)) throw std::invalid_argument(error);
  FeModesJobResult r;
  BeamMesh mesh;
  mesh.length_m = p.mast.length_m;
  mesh.bending_stiffness_Nm2 = in.bending_stiffness_Nm2;
  mesh.mass_per_length_kg_per_m = in.mass_per_length_kg_per_m.value_or(p.mast.mass_per_length_kg_per_m);
  mesh.elements = in.elements;
  r.system = AssembleFeSystem(p, mesh, in.pitch_angle_rad);

  SparseModesOptions eigen = in.eigen;
  eigen.modes = in.modes + in.convergence_modes;
  r.modes = LowestModes(r.system.stiffness, r.system.mass, eigen);
  if (r.modes.termination == SparseModesTermination::kShiftSingular)
    throw FeModesInputError("fe_modes.shift_rad2_per_s2",
                            "the shift " + ShortNumber(in.eigen.shift_rad2_per_s2) +
                                " rad^2/s^2 is an eigenvalue of the FE model (K - sigma M is singular)");
  // A solve that did not converge is the job's result (exit 3), not an error.
  if (!r.modes.success()) return r;
  RefineEigenvaluesByEnergy(r.system, &r.modes);

  // Sensors at the top and at the crossover point of the idealised mast's
  // second mode (section 2.2, appendix C).
  const MastDataParameters data;
  const MastIdealization mast = IdealizeMast(data);
  const CantileverBeam beam2{data.length_m, data.bending_stiffness_Nm2, mast.mass_per_length_mode2,
                             {mast.tip_mass_kg, mast.tip_inertia_kgm2}};
  r.crossover_m = CrossoverPoint(beam2, NaturalFrequencies(beam2, 2)[1]) * p.mast.length_m;

  const AntennaModel consistent(p, ModelVariant::kConsistent), report(p, ModelVariant::kReport1992);
  r.consistent = RunModesJob(consistent, in.pitch_angle_rad);
  r.report1992 = RunModesJob(report, in.pitch_angle_rad);

  auto sensors_of = [&](const AntennaModel& m) {
    MastSensorGeometry g;
    g.link1_length_m = m.link1_length_m();
    g.link2_length_m = m.link2_length_m();
    g.crossover_m = r.crossover_m;
    return g;
  };
  const Eigen::MatrixXd shapes_all = r.modes.vectors;
  // Open loop: the sensors do not enter.
  FeModalModel open_full = ReduceToModes(r.system, r.modes.eigenvalues, shapes_all,
                                         FeSensorMatrix(r.system, sensors_of(consistent)));
  AddModalDamping(in.structural_damping_ratio, &open_full);
  r.open_loop_eigenvalues = EigenvaluesByModulus(ModalStateMatrix(open_full.Truncated(in.modes), nullptr));

  for (size_t i = 0; i < in.controllers.size(); ++i) {
    const FeController& c = in.controllers[i];
    const AntennaModel& m = c.designed_on == ModelVariant::kConsistent ? consistent : report;
    FeControllerResult cr;
    cr.controller = c;
    std::string why;
    if (!GainsInSi(m, c.gains, c.units, &cr.gains_si, &why))
      throw FeModesInputError("fe_modes.controllers[" + std::to_string(i) + "].values", why);
    cr.gains_report = cr.gains_si / m.normalization_kgm2();
    FeModalModel full =
        ReduceToModes(r.system, r.modes.eigenvalues, shapes_all, FeSensorMatrix(r.system, sensors_of(m)));
    AddModalDamping(in.structural_damping_ratio, &full);
    cr.eigenvalues = EigenvaluesByModulus(ModalStateMatrix(full.Truncated(in.modes), &cr.gains_si));
    const Eigen::VectorXcd more = EigenvaluesByModulus(ModalStateMatrix(full, &cr.gains_si));
    cr.truncation_change = LargestChange(cr.eigenvalues, more, 8);
    DesignPlant plant;
    plant.system = Linearize(m, in.pitch_angle_rad);
    plant.normalization_kgm2 = m.normalization_kgm2();
    cr.four_dof_eigenvalues = SortedByModulus(ClosedLoopEigenvalues(plant, cr.gains_report));
    r.controllers.push_back(cr);
  }
  if (in.cantilever_check) CantileverCheck(in, &r);
  return r;
}

}  // namespace antenna
