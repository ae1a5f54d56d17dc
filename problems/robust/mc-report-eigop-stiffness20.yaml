# The report's EIGOP 10 % gains (5.5, as printed) on the report-1992 model with +-20 % stiffness.
name: robust/mc-report-eigop-stiffness20
kind: montecarlo
variant: report-1992
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-9.0716e-3, 3.6000e-3, 2.0000e-3, -2.3008e-4, -6.4060e-2, 1.9892e-2, 2.7535e-3, 1.5554e-3]}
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
