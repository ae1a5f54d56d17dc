# Section 5.5: the report's gain design, program EIGOP: 10 % damping in all
# four modes at the final pitch angle, from g_initial, in 10 homotopy steps.
name: consistent/eigop-10pct
kind: design
variant: consistent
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
  # the consistent model's own bang-bang maneuver, state at tau2, Theta3 - pi/2
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
