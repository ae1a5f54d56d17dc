#--set design.solver=LD_MMA
#--set verification.horizon_s=60
# The fastest decay the 30 Nm motor allows, consistent model, from its own simulated post-maneuver state.
name: consistent/max-decay-30Nm
kind: design
variant: consistent
plots: true
design:
  method: max_decay
  solver: LD_SLSQP
  max_torque_Nm: 30          # the limit (min_norm, max_decay); the scale of s (min_peak_torque)
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
  # initial_gains: the start; default the EIGOP 10 % design
verification:
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
