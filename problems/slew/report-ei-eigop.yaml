# EI-shaped (V = 5 %) bang-bang on the three flexible modes at 90 deg, then EIGOP damping (report-1992).
name: slew/report-ei-eigop
kind: slew
variant: report-1992
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  profile: {type: shaped, shaper: ei, ei_tolerance: 0.05}
  damping:
    units: report
    values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]   # the same profile and gains with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
