# Section 5.5: the report's gain design, program EIGOP: 10 % damping in all
# four modes at the final pitch angle, from g_initial, in 10 homotopy steps.
name: report-1992/eigop-10pct
kind: design
variant: report-1992
plots: true
description: >
  Minimum-norm eigenvalue-sensitivity iteration (Bodden & Junkins, 5.2-5.4)
  with targets beta_k = 0.1 and omega_k from (5.66) for all four modes.
design:
  method: eigop
  pitch_angle_deg: 90
  modes: [1, 2, 3, 4]
  damping_ratio: 0.1
  target_frequencies: true
  homotopy_steps: 10          # N1
  max_inner_iterations: 10    # N2 of the listing
  tolerance: 1.0e-5           # the listing's relative error
  initial_gains: [0, 0, 0.002, 0, 0, 0.003, 0.003, 0]
verification:
  # the tau2 column of the table in 3.5, Theta3 - pi/2
  initial_state: [2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3]
  horizon_s: 120
  saturation_Nm: 30
published:
  - {quantity: "5.5 gain g1 [-]", path: /gains/report_units/0, printed: "-9.0716E-3", tolerance_rel: 1.0e-3, why: "the issue's 0.1 % per component; the report prints 5 digits"}
  - {quantity: "5.5 gain g2 [-]", path: /gains/report_units/1, printed: "3.6000E-3", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g3 [-]", path: /gains/report_units/2, printed: "2.0000E-3", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g4 [-]", path: /gains/report_units/3, printed: "-2.3008E-4", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g5 [-]", path: /gains/report_units/4, printed: "-6.4060E-2", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g6 [-]", path: /gains/report_units/5, printed: "1.9892E-2", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g7 [-]", path: /gains/report_units/6, printed: "2.7535E-3", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 gain g8 [-]", path: /gains/report_units/7, printed: "1.5554E-3", tolerance_rel: 1.0e-3, why: "0.1 % per component"}
  - {quantity: "5.5 closed loop: damping ratio, mode 1", path: /closed_loop/damping_ratios/0, printed: "0.10", tolerance_rel: 1.0e-4, why: "the design target; the iteration stops at a relative error of 1e-5"}
  - {quantity: "5.5 closed loop: damping ratio, mode 4", path: /closed_loop/damping_ratios/3, printed: "0.10", tolerance_rel: 1.0e-4, why: "as mode 1"}
  - {quantity: "5.5: gain corrections per homotopy step (\"only 3\")", path: /eigop/history/0/iterations, printed: "3", check: false, why: "the report says 3 per step; here 3 in the first step and 2 in each later one"}
  - {quantity: "5.5: maximum control torque [Nm]", path: /peak_torque_Nm, printed: "23", check: false, why: "read off diagram 5.6; computed: the peak of the linear closed loop from the tau2 state"}
