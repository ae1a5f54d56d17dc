# The fastest decay the 30 Nm motor allows from the report's post-maneuver state (epigraph: max s, -Re lambda_k >= s, |u(t_i)| <= 30 Nm).
name: report-1992/max-decay-30Nm
kind: design
variant: report-1992
plots: true
design:
  method: max_decay
  solver: LD_SLSQP           # the gradient solver that reaches the best designs here (results/benchmarks.md)
  max_torque_Nm: 30          # the limit (min_norm, max_decay); the scale of s (min_peak_torque)
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
  # initial_gains: the start; default the EIGOP 10 % design
verification:
  initial_state: [2.053e-4, 4.311e-4, -1.7963e-3, 9.252e-4, -6.438e-6, -1.157e-4, -6.173e-3, 9.496e-3]
  horizon_s: 120
  saturation_Nm: 30
