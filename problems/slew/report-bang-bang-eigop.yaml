# The report's own sequence: the open-loop bang-bang of section 3.5 (tau2 =
# 146.263 s, the rigid-body minimum time), then the EIGOP gains of section 5.5
# with the motor clipped at 30 Nm (section 5.6), on the report-1992 model.
name: slew/report-bang-bang-eigop
kind: slew
variant: report-1992
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  profile: {type: bang_bang}
  damping:
    units: report
    values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]   # the same profile and gains with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
