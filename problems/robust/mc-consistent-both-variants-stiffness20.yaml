# The cross-variant design (problems/robust/both-variants.yaml: one gain vector for the report-1992 and the consistent model) on the consistent model with +-20 % stiffness.
name: robust/mc-consistent-both-variants-stiffness20
kind: montecarlo
variant: consistent
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-0.04160343962, 0.009099721871, 0.001342362767, 0.000239991839, -0.081905601, -0.006826240312, 0.01069724216, 0.007601193045]}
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
