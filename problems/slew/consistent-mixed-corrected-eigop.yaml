# Mixed shaping (EI on mode 1, ZV on modes 2 and 3) of the bang-bang, with the final-angle and
# final-rate correction designed on the nonlinear model (slew_design with no
# switches: the angle trim and the middle switch's shift that bring the rigid
# mode to rest at 90 deg), then EIGOP damping (consistent).
name: slew/consistent-mixed-corrected-eigop
kind: slew_design
variant: consistent
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  damping:
    units: report
    values: [-0.02962710727, 0.02306327029, 0.002000000064, -0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]   # the designed profile re-simulated with lambda1, lambda2, lambda4 scaled
  horizon_s: 600
  output_points: 6001
design:
  switches: 0          # the shaped bang-bang itself; only the corrections are designed
  starts: 1
  shaper: [ei, zv, zv]   # one per mode: EI on the slow mast mode, ZV on the others
  modes: [1, 2, 3]
  margin: 1.0          # |error| <= the band for window_s after the slew
  window_s: 60
