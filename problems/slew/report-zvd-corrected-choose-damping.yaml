# The zvd corrected slew of report-zvd-corrected-eigop.yaml, with the damping after it chosen
# among the model's three gain designs (tests/golden/) by the worst time to
# quiet over the nominal model and +-20 % stiffness (report-1992).
name: slew/report-zvd-corrected-choose-damping
kind: slew_design
variant: report-1992
plots: true
slew:
  angle_deg: 90
  torque_Nm: 30
  band_urad: 10
  stiffness_scalings: [0.8, 1.2]
  horizon_s: 600
  output_points: 6001
design:
  switches: 0
  starts: 1
  shaper: zvd
  modes: [1, 2, 3]
  margin: 1.0
  window_s: 60
  damping_candidates:
    - {name: eigop-10pct, units: report, values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]}
    - {name: max-decay-30Nm, units: report, values: [-0.07971556516, 0.02922390255, 0.001419449312, 0.0008375865894, -0.3800302969, 0.1509784021, 0.01166920063, 0.009195567038]}
    - {name: min-peak-torque-10pct, units: report, values: [-0.2459728855, 0.1322389268, 0.007920413599, 0.007763893813, -0.06380655823, 0.04647200092, 0.008372906642, 0.005432077365]}
