# The nominal max-decay design of the report-1992 model (tests/golden/report-1992--max-decay-30Nm.json) with +-20 % stiffness.
name: robust/mc-report-max-decay-stiffness20
kind: montecarlo
variant: report-1992
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-0.1726420819, 0.06127791809, 0.001643179637, 0.0009180028717, -0.388562921, 0.1466370859, 0.01481856327, 0.01148464008]}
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
