#include "jobs/fe_modes_job.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "design/controller.h"
#include "jobs/maneuver_job.h"
#include "linear/linearization.h"
#include "sim/simulation.h"

namespace antenna {
namespace {

std::string ShortNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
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

// The slew on the FE mast, then each controller's clipped closed loop, and
// the same on its 4-DOF variant from that variant's own maneuver.
void Responses(const SystemParameters& p, const FeModesJobInput& in, const AntennaModel& consistent,
               const AntennaModel& report, FeModesJobResult* r) {
  const auto& opt = in.response;
  const FeSystem& s = r->system;
  // The 4-DOF model's bang-bang profile (3.45)-(3.47): the rigid antenna
  // inertia is the same in both variants and on the FE mast.
  const TorqueProfile profile =
      BangBangProfile(opt.saturation_Nm, consistent.RigidAntennaInertia(), in.pitch_angle_rad);
  FeManeuverOptions mo;
  mo.beam_modes = opt.maneuver_beam_modes;
  mo.structural_damping_ratio = in.structural_damping_ratio;  // the slew on the damped mast too
  mo.integrator.control = in.control;
  FeSlew slew;
  slew.maneuver = SimulateFeManeuver(p, s.mesh, profile, in.pitch_angle_rad, mo);
  if (slew.maneuver.termination == IntegrationTermination::kTimeLimit) throw TimeLimitReached{};
  if (!slew.maneuver.completed()) {
    r->incomplete_slew = slew.maneuver;
    return;
  }
  const Eigen::MatrixXd phi = r->modes.vectors.leftCols(opt.modes);
  auto project = [&](const Eigen::VectorXd& q, Eigen::VectorXd* eta, double* residual) {
    *eta = phi.transpose() * (s.mass * q);
    const Eigen::VectorXd rest = q - phi * *eta;
    const double qq = q.dot(s.mass * q);
    *residual = qq > 0.0 ? std::sqrt(std::max(0.0, rest.dot(s.mass * rest)) / qq) : 0.0;
  };
  project(slew.maneuver.q, &slew.eta, &slew.projection_residual);
  project(slew.maneuver.qd, &slew.eta_rate, &slew.projection_residual_rate);
  // The dish's pointing angle w'(L) + th3 + th4 on the modal coordinates.
  const Eigen::VectorXd dish = (phi.row(s.top_slope()) + phi.row(s.gimbal()) + phi.row(s.dish())).transpose();

  for (size_t i = 0; i < r->controllers.size(); ++i) {
    if (in.control && in.control->TimeUp()) throw TimeLimitReached{};
    FeControllerResult& cr = r->controllers[i];
    const AntennaModel& m = cr.controller.designed_on == ModelVariant::kConsistent ? consistent : report;
    MastSensorGeometry g;
    g.link1_length_m = m.link1_length_m();
    g.link2_length_m = m.link2_length_m();
    g.crossover_m = r->crossover_m;
    FeModalModel modal = ReduceToModes(s, r->modes.eigenvalues.head(opt.modes), phi, FeSensorMatrix(s, g));
    AddModalDamping(in.structural_damping_ratio, &modal);
    IntegratorOptions io = FeManeuverIntegrator();
    io.control = in.control;
    cr.fe_response = SimulateFeClippedResponse(modal, dish, cr.gains_si, slew.eta, slew.eta_rate,
                                               opt.saturation_Nm, opt.horizon_s, opt.samples, io);
    if (cr.fe_response->termination == IntegrationTermination::kTimeLimit) throw TimeLimitReached{};
    // The 4-DOF variant: its own maneuver, then its clipped linear loop.
    MotorLaw motor;
    motor.profile = BangBangProfile(opt.saturation_Nm, m.RigidAntennaInertia(), in.pitch_angle_rad);
    SimulationSetup setup;
    setup.t_end_s = motor.profile.end_time_s();
    setup.output_points = 2;
    const SimulationResult slew4 = SimulateNonlinear(m, motor, setup);
    if (!slew4.integration.completed()) throw std::runtime_error("the 4-DOF slew did not complete");
    ResponseJobInput ri;
    ri.plant = ResponseJobInput::Plant::kLinear;
    ri.pitch_angle_rad = in.pitch_angle_rad;
    ri.initial_deviation = slew4.integration.x.back();
    ri.initial_deviation[2] -= in.pitch_angle_rad;
    ri.horizon_s = opt.horizon_s;
    ri.output_points = opt.samples;
    ri.gains_si = cr.gains_si;
    ri.saturation_Nm = opt.saturation_Nm;
    const ResponseJobResult r4 = RunResponseJob(m, ri);
    cr.four_dof_completed = r4.completed();
    cr.four_dof_peak_torque_Nm = r4.peak_torque_Nm;
    cr.four_dof_settling_time_s = r4.settling_time_s;
    cr.four_dof_saturated = r4.saturated;
  }
  r->slew = slew;
}

}  // namespace

const OptionSchema<FeModesJobInput>& FeMeshSchema() {
  using O = FeModesJobInput;
  static const OptionSchema<O> schema = {
      IntegerOption("elements", &O::elements, 1, kMaxFeJobElements, "beam elements of the mast"),
  };
  return schema;
}

const OptionSchema<FeModesJobInput>& FeModesSchema() {
  using O = FeModesJobInput;
  static const OptionSchema<O> schema = {
      // The Lanczos iteration computes modes + convergence_modes, at most
      // kMaxSparseModes (IsValid checks the sum): each end leaves room for
      // the other's least value.
      IntegerOption("modes", &O::modes, 4, kMaxSparseModes - 1,
                    "FE modes computed and used (modes + convergence_modes at most 1000)", "the 4-DOF model's modes"),
      IntegerOption("convergence_modes", &O::convergence_modes, 1, kMaxSparseModes - 4,
                    "extra modes for the Lanczos iteration's convergence"),
      NumberOption("structural_damping_ratio", &O::structural_damping_ratio, Closed(0.0, 0.2), "",
                   "modal damping of every FE mode"),
  };
  return schema;
}

const OptionSchema<FeModesJobInput::Response>& FeResponseSchema() {
  using O = FeModesJobInput::Response;
  static const OptionSchema<O> schema = {
      NumberOption("saturation_Nm", &O::saturation_Nm, Closed(kMinTorqueNm, kMaxTorqueNm), "Nm",
                   "the motor's limit, also the slew torque"),
      NumberOption("horizon_s", &O::horizon_s, Closed(kMinSimulatedTimeS, 1e4), "s", "simulated after the slew"),
      IntegerOption("samples", &O::samples, 2, kMaxOutputPoints, "output samples of each response"),
  };
  return schema;
}

bool FeModesJobInput::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!(std::abs(pitch_angle_rad) <= kMaxPitchAngleDeg * std::numbers::pi / 180.0))
    return fail("fe_modes.pitch_angle_deg: must be within +-" + std::to_string(static_cast<int>(kMaxPitchAngleDeg)));
  std::string inner;
  if (!CheckOptions(FeMeshSchema(), *this, &inner)) return fail("fe_modes.mesh." + inner);
  if (!(std::isfinite(bending_stiffness_Nm2) && bending_stiffness_Nm2 > 0.0))
    return fail("fe_modes.mesh.bending_stiffness_Nm2: must be positive");
  if (mass_per_length_kg_per_m && !(std::isfinite(*mass_per_length_kg_per_m) && *mass_per_length_kg_per_m > 0.0))
    return fail("fe_modes.mesh.mass_per_length_kg_per_m: must be positive");
  if (!CheckOptions(FeModesSchema(), *this, &inner)) return fail("fe_modes." + inner);
  // Each is in range on its own; the Lanczos iteration computes their sum
  // (SparseModesOptions::modes, at most kMaxSparseModes).
  if (modes + convergence_modes > kMaxSparseModes)
    return fail("fe_modes.modes: modes + convergence_modes must be at most " + std::to_string(kMaxSparseModes) +
                ", found " + std::to_string(modes) + " + " + std::to_string(convergence_modes) + " = " +
                std::to_string(modes + convergence_modes));
  const long coordinates = 2L * elements + 2;
  if (modes + convergence_modes >= coordinates)
    return fail("fe_modes.modes: modes + convergence_modes = " + std::to_string(modes + convergence_modes) +
                " but the model on " + std::to_string(elements) + " elements has " + std::to_string(coordinates) +
                " coordinates (at most " + std::to_string(coordinates - 1) + ")");
  SparseModesOptions e = eigen;
  e.modes = modes + convergence_modes;
  std::string sub;
  if (!e.IsValid(&sub)) return fail("fe_modes." + sub);
  if (response.enabled) {
    if (controllers.empty()) return fail("fe_modes.response.enabled: the response needs controllers");
    if (!CheckOptions(FeResponseSchema(), response, &inner)) return fail("fe_modes.response." + inner);
    if (response.maneuver_beam_modes < 1 || response.maneuver_beam_modes > kMaxManeuverBeamModes ||
        response.maneuver_beam_modes >= 2 * elements)
      return fail("fe_modes.response.maneuver_beam_modes: must be between 1 and " +
                  std::to_string(kMaxManeuverBeamModes) + " and below the mesh's 2n coordinates");
    if (response.modes < 4 || response.modes > modes)
      return fail("fe_modes.response.modes: must be between 4 and fe_modes.modes (" + std::to_string(modes) + ")");
    if (!(pitch_angle_rad > 0.0))
      return fail("fe_modes.pitch_angle_deg: the slew goes from 0 to the pitch angle: it must be positive");
  }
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
  eigen.control = in.control;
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
  r.crossover_m = IdealizedMastCrossover(MastDataParameters{}) * p.mast.length_m;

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
    cr.four_dof_eigenvalues = SortByModulus(ClosedLoopEigenvalues(plant, cr.gains_report));
    cr.margins = ComputeLoopMargins(FeModalSystem(full.Truncated(in.modes)), StateFeedbackController(cr.gains_si));
    cr.four_dof_margins = ComputeLoopMargins(plant, cr.gains_report);
    r.controllers.push_back(cr);
  }
  if (in.control && in.control->TimeUp()) throw TimeLimitReached{};
  if (in.response.enabled) Responses(p, in, consistent, report, &r);
  if (in.cantilever_check) CantileverCheck(in, &r);
  return r;
}

}  // namespace antenna
