# Section 5.5: active damping with the report's gain vector (program IVPC, closed loop).
name: report-1992/active-damping
kind: response
variant: report-1992
plots: true
description: >
  Closed loop u = -mL^3 g.z on the linearized system at 90 deg from the end of the maneuver, 120 s (diagrams 5.1-5.6).
response:
  plant: linear
  pitch_angle_deg: 90
  # the tau2 column of the table in 3.5, Theta3 - pi/2 = 1.5690 - 1.5708 = -1.7963e-3 rad
  initial_state: [2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3]
  horizon_s: 120
  output_points: 2401
  gains:
    units: report
    values: [-9.0716e-3, 3.6000e-3, 2.0000e-3, -2.3008e-4, -6.4060e-2, 1.9892e-2, 2.7535e-3, 1.5554e-3]
published:
  - quantity: "5.5: maximum control torque [Nm]"
    path: /peak_torque_Nm
    printed: "23"
    check: false
    why: "read off diagram 5.6 by the report; the computed peak is at the first sample, from the tau2 state"
  - quantity: "5.5: dish angle amplitude at 6 s [rad]"
    path: /peak_dish_angle_rad
    printed: "2350E-6"
    check: false
    why: "read off a diagram; the computed value is the peak over the whole run"
