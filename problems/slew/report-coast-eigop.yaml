# Section 3.7: motor off after accelerating, on again after half a period of the first flexible mode; then EIGOP damping (report-1992).
name: slew/report-coast-eigop
kind: slew
variant: report-1992
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  profile: {type: bang_coast_bang}
  damping:
    units: report
    values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]   # the same profile and gains with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
