# The robust stiffness design (problems/consistent/robust-max-decay-stiffness20.yaml; results/consistent/robust-max-decay-stiffness20) with +-20 % stiffness: the same box and members as the nominal designs.
name: robust/mc-consistent-robust-max-decay-stiffness20
kind: montecarlo
variant: consistent
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [0.02745852699, -0.02541825256, 0.00240220883, 0.005730932475, 0.1391698278, 0.09080599604, 0.04836499858, 0.03239184045]}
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
