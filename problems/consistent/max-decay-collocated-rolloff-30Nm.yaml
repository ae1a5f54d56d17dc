# The collocated max_decay (the gimbal angle and rate only) measured through
# a first-order roll-off of 20 rad/s on each signal: a controller with two
# states, designed, re-checked, margined and verified on the nonlinear
# model as realised (its filter states start at 0 when the loop closes).
name: consistent/max-decay-collocated-rolloff-30Nm
kind: design
variant: consistent
plots: true
design:
  method: max_decay
  solver: LD_SLSQP
  controller: measured_states
  measured_states: [th3_minus_alpha_rad, th3_rate_rad_s]
  measurement_filter_rad_s: 20   # the roll-off corner of every measured signal [rad/s]
  max_torque_Nm: 30          # the limit
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
verification:
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
