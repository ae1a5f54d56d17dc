# Section 3.5: the open-loop pitch maneuver 0 -> 90 deg with +-30 Nm, then
# 70 s free (program IVP), on the consistent model.
name: consistent/pitch-maneuver
kind: maneuver
variant: consistent
plots: true
description: >
  Bang-bang maneuver of the antenna from 0 to 90 deg (3.1, 3.45-3.47) and 70 s
  of free vibration; nonlinear equations of motion (3.23) from the model's T, V, Q.
maneuver:
  profile: {type: bang_bang, torque_Nm: 30, angle_deg: 90}
  free_time_s: 70
  output_points: 2161
# integrator: the defaults (dop853, rtol 1e-11, atol 1e-13)
