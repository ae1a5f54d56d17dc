#ifndef ANTENNA_JOBS_FE_MODES_JOB_H_
#define ANTENNA_JOBS_FE_MODES_JOB_H_

// Job "fe_modes": the system on the finite-element mast (fe/fe_system.h),
// open loop and with the 4-DOF designs' gains applied through the sensors
// of appendix C and the motor: where the 4-DOF reduction holds, and what the
// controllers do to the modes it leaves out (control and observation
// spillover). Also the FE cantilever of section 2.2 against the analytic
// one (table 2.2, the crossover point, the mesh convergence).

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "core/option_schema.h"
#include "design/closed_loop.h"
#include "fe/fe_analysis.h"
#include "fe/fe_maneuver.h"
#include "jobs/modes_job.h"
#include "jobs/response_job.h"
#include "model/antenna_model.h"
#include "robust/loop_margins.h"

namespace antenna {

/// Bound on the elements of a job's mesh. Beyond it rounding, not the mesh,
/// limits the lowest frequency: measured on the cantilever with the energy
/// quotient, omega1's error is 5e-14 at 512 elements, 2e-10 at 1024,
/// 1.4e-8 at 2048 and 3.9e-7 at 4096 (design/fe-model.md). BeamMesh itself
/// takes up to kMaxBeamElements for cost studies (the scale benchmark).
inline constexpr int kMaxFeJobElements = 2000;

/// Bound on the controllers of one job.
inline constexpr int kMaxFeControllers = 64;

/// A gain vector designed on a 4-DOF variant. Its sensors reconstruct
/// th1, th2 with that variant's L1, L2 (appendix C).
struct FeController {
  std::string name;
  ModelVariant designed_on = ModelVariant::kConsistent;
  Vector8d gains = Vector8d::Zero();  ///< as given
  GainUnits units = GainUnits::kReport;
};

struct FeModesJobInput {
  double pitch_angle_rad = 1.5707963267948966;  ///< fe_modes.pitch_angle_deg
  /// fe_modes.mesh: elements, EI; the length is the model's L.
  int elements = 200;
  double bending_stiffness_Nm2 = 32.39e6;
  /// Unset: the 4-DOF model's m (2.12).
  std::optional<double> mass_per_length_kg_per_m;
  /// fe_modes.modes: the lowest FE modes of the modal reduction (r). The
  /// default 60 moves the eight lowest closed-loop eigenvalues of every
  /// committed design by less than 1e-6 1/s when 10 modes are added
  /// (measured on 200 elements: 7.3e-7 at most; 1.8e-5 with 30 modes).
  int modes = 60;
  /// fe_modes.convergence_modes: the closed loop is solved again on
  /// r + this many modes; the change of its eight lowest eigenvalues is
  /// reported (the reduction's truncation check).
  int convergence_modes = 10;
  /// fe_modes.shift_rad2_per_s2 and the Lanczos settings (modes is set from
  /// the two counts above).
  SparseModesOptions eigen;
  /// fe_modes.structural_damping_ratio: modal damping zeta of every FE mode,
  /// [0, 0.2]. The report's model has none (0, the default).
  double structural_damping_ratio = 0.0;
  /// fe_modes.cantilever_check: the FE cantilever of table 2.2 at this mesh
  /// and its convergence on 2, 4, ..., 256 elements.
  bool cantilever_check = true;
  std::vector<FeController> controllers;
  /// The time limit (set by the job runner): checked in the Lanczos steps,
  /// the FE slew and between the controllers (TimeLimitReached).
  const RunControl* control = nullptr;
  /// fe_modes.response: the bang-bang slew 0 -> pitch_angle_deg with
  /// +-saturation_Nm simulated on the FE mast (fe/fe_maneuver.h), then each
  /// controller's clipped closed loop on the modal model from that state,
  /// beside the 4-DOF variant's from its own maneuver. Off by default
  /// (enabled: false); needs controllers.
  struct Response {
    bool enabled = false;
    double saturation_Nm = 30.0;  ///< the motor's limit, also the slew torque
    double horizon_s = 120.0;     ///< after the slew
    int samples = 1201;
    /// The beam modes of the slew model. 8 moves the end state's top slope
    /// by 0.3 % from 20 modes' (4: 8 %), at a quarter of the cost.
    int maneuver_beam_modes = 8;
    /// The system modes of the clipped closed loop (<= modes; the time
    /// response needs fewer than the eigenvalues' truncation check).
    int modes = 20;
  } response;

  /// Errors name the problem-file key (fe_modes.*) first.
  bool IsValid(std::string* error) const;
};
/// The scalar keys of `fe_modes.mesh:`, `fe_modes:` and `fe_modes.response:`
/// (core/option_schema.h).
const OptionSchema<FeModesJobInput>& FeMeshSchema();
const OptionSchema<FeModesJobInput>& FeModesSchema();
const OptionSchema<FeModesJobInput::Response>& FeResponseSchema();

/// One row of table 2.2 on the FE mast.
struct FeTipCase {
  TipLoad tip;
  double omega1_rad_s = 0.0, omega2_rad_s = 0.0;                  ///< FE (m1 and m2 beams)
  double analytic_omega1_rad_s = 0.0, analytic_omega2_rad_s = 0.0; ///< (2.8)
  double crossover_x_over_L = -1.0, analytic_crossover_x_over_L = -1.0;  ///< second mode
};

/// FE error of the both-tips case against (2.8) on a mesh.
struct FeConvergenceRow {
  int elements = 0;
  double omega1_relative_error = 0.0, omega2_relative_error = 0.0;
};

struct FeControllerResult {
  FeController controller;
  Vector8d gains_si = Vector8d::Zero();
  Vector8d gains_report = Vector8d::Zero();
  /// The FE closed loop on r modes, by modulus (2r).
  Eigen::VectorXcd eigenvalues;
  /// The 4-DOF closed loop of the variant it was designed on, by modulus (8).
  Eigen::VectorXcd four_dof_eigenvalues;
  /// Largest change of the eight lowest FE eigenvalues from r to
  /// r + convergence_modes modes [1/s].
  double truncation_change = 0.0;
  /// The loop broken at the motor (robust/loop_margins.h) on the FE mast's
  /// r modes through the sensors (FeModalSystem), and on the 4-DOF variant;
  /// margins presume a stable closed loop (closed_loop_stable false: none).
  LoopMargins margins, four_dof_margins;
  /// With response.enabled: the FE and 4-DOF clipped closed loops.
  std::optional<FeClippedResponse> fe_response;
  double four_dof_peak_torque_Nm = 0.0, four_dof_settling_time_s = -1.0;
  bool four_dof_saturated = false, four_dof_completed = false;
};

/// The FE slew of response.enabled and its projection on the r modes.
struct FeSlew {
  FeManeuverResult maneuver;
  Eigen::VectorXd eta, eta_rate;  ///< the state's modal coordinates (r)
  /// ||q - Phi eta||_M / ||q||_M of the displacements and of the rates.
  double projection_residual = 0.0, projection_residual_rate = 0.0;
};

struct FeModesJobResult {
  FeSystem system;  ///< matrices at the pitch angle
  SparseModes modes;  ///< r + convergence_modes lowest modes
  double crossover_m = 0.0;  ///< kL of the sensors
  /// Open loop on r modes (with the gimbal damper), by modulus (2r).
  Eigen::VectorXcd open_loop_eigenvalues;
  /// The 4-DOF variants at the same parameters and pitch angle.
  ModesJobResult consistent, report1992;
  std::vector<FeTipCase> cantilever;
  std::vector<FeConvergenceRow> convergence;
  std::vector<FeControllerResult> controllers;
  std::optional<FeSlew> slew;
  /// The FE slew when it ended before the profile's end other than at the
  /// time limit (max_steps, diverged, failed): the job's result is that
  /// failure, without the responses (no slew, no controller's response).
  std::optional<FeManeuverResult> incomplete_slew;
};

/// Thrown when the input is fine in itself but not for this model (a
/// shift on an eigenvalue, more modes than coordinates, gains out of range):
/// `key` is the problem-file key.
struct FeModesInputError : std::invalid_argument {
  FeModesInputError(std::string k, const std::string& what) : std::invalid_argument(what), key(std::move(k)) {}
  std::string key;
};

/// Runs the job. `parameters` are the 4-DOF model's (the FE mast replaces
/// its two links and springs). If the FE eigen-solution does not converge
/// the result ends there (modes.termination says how). Throws
/// FeModesInputError (see above), and std::runtime_error if a cantilever
/// check's small solve fails.
FeModesJobResult RunFeModesJob(const SystemParameters& parameters, const FeModesJobInput& input);

}  // namespace antenna

#endif  // ANTENNA_JOBS_FE_MODES_JOB_H_
