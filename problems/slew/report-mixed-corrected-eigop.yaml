# Mixed shaping (ZVD on mode 1, ZV on modes 2 and 3) of the bang-bang, with the final-angle and
# final-rate correction designed on the nonlinear model (slew_design with no
# switches: the angle trim and the middle switch's shift that bring the rigid
# mode to rest at 90 deg), then EIGOP damping (report-1992).
name: slew/report-mixed-corrected-eigop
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
  stiffness_scalings: [0.8, 1.2]   # the designed profile re-simulated with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
design:
  switches: 0          # the shaped bang-bang itself; only the corrections are designed
  starts: 1
  shaper: [zvd, zv, zv]   # one per mode: ZVD on the slow mast mode, ZV on the others
  modes: [1, 2, 3]
  margin: 1.0          # |error| <= the band for window_s after the slew
  window_s: 60
