# The ei corrected slew of consistent-ei-corrected-eigop.yaml, with the damping after it chosen
# among the model's three gain designs (tests/golden/) by the worst time to
# quiet over the nominal model and +-20 % stiffness (consistent).
name: slew/consistent-ei-corrected-choose-damping
kind: slew_design
variant: consistent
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
  shaper: ei
  modes: [1, 2, 3]
  margin: 1.0
  window_s: 60
  damping_candidates:
    - {name: eigop-10pct, units: report, values: [-0.02962710727, 0.02306327029, 0.002000000064, -0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]}
    - {name: max-decay-30Nm, units: report, values: [-0.2456150148, 0.1869437266, 0.001659989581, 0.004250487805, 0.00292314882, 0.0198084632, 0.007472437334, 0.002006871115]}
    - {name: min-peak-torque-10pct, units: report, values: [-0.02410144417, 0.04670985481, 0.00692446141, 0.01988607065, 0.00838660623, 0.01207685975, 0.004574785589, 0.001849625568]}
