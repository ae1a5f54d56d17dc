# The symmetric multi-switch bang-bang (three switches in each half, started
# from the profiles that cancel the three modes of the linearized model at
# 90 deg), switch times optimized by COBYLA on the nonlinear model with the
# final-angle and rate correction, then EIGOP damping (report-1992). It does
# not reach the constraint: design/slew.md says why.
name: slew/report-switches3-eigop
kind: slew_design
variant: report-1992
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  damping:
    units: report
    values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]
  horizon_s: 600
  output_points: 6001
design:
  switches: 3
  starts: 4
  seed: 1
  margin: 1.0
  window_s: 60
  max_evaluations: 200
