# The consistent model's own EIGOP 10 % gains (tests/golden/consistent--eigop-10pct.json) with +-20 % stiffness.
name: robust/mc-consistent-eigop-stiffness20
kind: montecarlo
variant: consistent
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-0.02962710727, 0.02306327029, 0.002000000064, -0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]}
uncertainty:                 # +-20 % on the mast's two springs and the dish spring
  sampling: latin_hypercube
  samples: 10000
  seed: 1
  parameters:
    mast:
      base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}    # lambda1
      joint_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}   # lambda2
    antenna:
      dish_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}    # lambda4
