# Case 3 of 4.4.1: servo motor on short circuit (D = 2.0e3 Nm s/rad), 5 minutes after the maneuver (diagrams 4.9-4.14).
name: report-1992/open-loop-case3
kind: response
variant: report-1992
plots: true
description: >
  Open-loop response on the linearized system at 90 deg from the end of the maneuver (program IVPC).
model:
  gimbal:
    damping_Nms_per_rad: 2.0e3
response:
  plant: linear
  pitch_angle_deg: 90
  # the tau2 column of the table in 3.5, Theta3 - pi/2 = 1.5690 - 1.5708 = -1.7963e-3 rad
  initial_state: [2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3]
  horizon_s: 300
  output_points: 3001
