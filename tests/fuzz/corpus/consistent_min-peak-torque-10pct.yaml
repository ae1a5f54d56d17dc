# The least peak motor torque with 10 % damping in every mode, consistent model, from its own simulated post-maneuver state.
name: consistent/min-peak-torque-10pct
kind: design
variant: consistent
plots: true
design:
  method: min_peak_torque
  solver: LD_SLSQP
  min_damping_ratio: 0.1     # min_norm, min_peak_torque
  max_torque_Nm: 30          # the limit (min_norm, max_decay); the scale of s (min_peak_torque)
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
  # initial_gains: the start; default the EIGOP 10 % design
verification:
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
