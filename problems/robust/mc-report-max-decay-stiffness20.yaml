# The nominal max-decay design of the report-1992 model (tests/golden/report-1992--max-decay-30Nm.json) with +-20 % stiffness.
name: robust/mc-report-max-decay-stiffness20
kind: montecarlo
variant: report-1992
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-0.07971556516, 0.02922390255, 0.001419449312, 0.0008375865894, -0.3800302969, 0.1509784021, 0.01166920063, 0.009195567038]}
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
