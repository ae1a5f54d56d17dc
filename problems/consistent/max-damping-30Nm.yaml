# The best least damping ratio the 30 Nm motor allows (the report asked a
# fixed 10 %), consistent model, from its own simulated post-maneuver state;
# every eigenvalue still decays at 0.01 1/s or faster.
name: consistent/max-damping-30Nm
kind: design
variant: consistent
plots: true
design:
  method: max_damping
  solver: LD_SLSQP
  max_torque_Nm: 30          # the limit
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
  min_decay_rate_per_s: 0.01 # sigma_min: a mode that turned real still decays
  # initial_gains: the start; default the EIGOP 10 % design
verification:
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
