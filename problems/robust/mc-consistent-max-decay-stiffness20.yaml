# The nominal max-decay design of the consistent model (tests/golden/consistent--max-decay-30Nm.json
# as of commit 1e1e841; the simulator change after it moved that multi-start optimum) with +-20 % stiffness.
name: robust/mc-consistent-max-decay-stiffness20
kind: montecarlo
variant: consistent
plots: true
montecarlo:
  pitch_angle_deg: 90
  gains: {units: report, values: [-0.2443287679, 0.1772346056, 0.003094189808, 0.00390435773, 0.02432077586, 0.02750931538, 0.01319573411, 0.005856174186]}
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
