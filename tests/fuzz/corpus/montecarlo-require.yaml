name: t/mc
kind: montecarlo
variant: consistent
montecarlo:
  gains: {units: report, values: [0, 0, 0.002, 0, 0, 0, 0.002, 0]}
  stability_floor_per_s: 1e-6
  require: {stable_fraction: 0.999, min_decay_rate_per_s: 0.01}
uncertainty:
  sampling: random
  samples: 20
  seed: 1
  parameters: {mast: {base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}}}
#--set montecarlo.require.max_peak_torque_Nm=30
