# ZV-shaped bang-bang on the consistent model, then its EIGOP gains.
name: slew/consistent-zv-eigop
kind: slew
variant: consistent
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  profile: {type: shaped, shaper: zv}
  damping:
    units: report
    values: [-0.02962710727, 0.02306327029, 0.002000000064, -0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]   # the same profile and gains with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
