# The designed controllers on the finite-element mast: the free gimbal of the
# designs (case 1 of 4.4, the motor closing the loop), final pitch angle.
# Gains in report units (5.37), copied from tests/golden/ and from the robust
# design summaries under results/ as of commit 1e1e841. The simulator change
# after it (DOP853, the series right-hand side) moved the simulated tau2 state
# by 1e-10 and with it the consistent max_decay and min_peak_torque
# multi-start optima (tests/golden/ now holds the new ones); the gains here
# stay the ones these results were computed with.
name: fe/spillover-free-gimbal-damped
kind: fe_modes
variant: consistent
plots: true
description: >
  The system on a 200-element Euler-Bernoulli mast, reduced to its lowest 60
  modes, 0.5 % modal damping in every mode; each 4-DOF design's gains applied through the sensors of appendix C
  (th1, th2 from the top and the crossover point) and the motor.
fe_modes:
  pitch_angle_deg: 90
  mesh: {elements: 200}
  modes: 60                  # + 10 for the truncation check
  convergence_modes: 10
  structural_damping_ratio: 0.005  # 0.5 % modal damping in every FE mode
  response:                  # the slew on the FE mast, then each design's clipped loop (30 Nm)
    enabled: true
    horizon_s: 120
  controllers:
    - name: report-printed
      designed_on: report-1992
      units: report
      values: [-0.0090716, 0.0036, 0.002, -0.00023008, -0.06406, 0.019892, 0.0027535, 0.0015554]
    - name: report-eigop-10pct
      designed_on: report-1992
      units: report
      values: [-0.009071598235, 0.003599949397, 0.001999999924, -0.0002300754357, -0.06405947288, 0.01989164241, 0.002753537045, 0.001555425665]
    - name: report-max-decay-30Nm
      designed_on: report-1992
      units: report
      values: [-0.07971556516, 0.02922390255, 0.001419449312, 0.0008375865894, -0.3800302969, 0.1509784021, 0.01166920063, 0.009195567038]
    - name: report-min-peak-torque-10pct
      designed_on: report-1992
      units: report
      values: [-0.2459728855, 0.1322389268, 0.007920413599, 0.007763893813, -0.06380655823, 0.04647200092, 0.008372906642, 0.005432077365]
    - name: consistent-eigop-10pct
      designed_on: consistent
      units: report
      values: [-0.02962710727, 0.02306327029, 0.002000000064, -0.002703838458, 0.01087222561, -0.01886248382, 0.002161643749, 0.002044325121]
    - name: consistent-max-decay-30Nm
      designed_on: consistent
      units: report
      values: [-0.2443287679, 0.1772346056, 0.003094189808, 0.00390435773, 0.02432077586, 0.02750931538, 0.01319573411, 0.005856174186]
    - name: consistent-min-peak-torque-10pct
      designed_on: consistent
      units: report
      values: [-0.0149013355, 0.05848824633, 0.01375304923, 0.02354126132, 0.04883755744, 0.03727565595, 0.01817800089, 0.01090733866]
    - name: consistent-robust-max-decay-stiffness20
      designed_on: consistent
      units: report
      values: [0.027458526988041847, -0.025418252563669114, 0.0024022088304370835, 0.005730932474507527, 0.1391698278399123, 0.09080599603931949, 0.04836499857540057, 0.032391840453406644]
    - name: both-variants
      designed_on: consistent
      units: report
      values: [-0.04160343961825717, 0.00909972187143676, 0.0013423627665161521, 0.00023999183895456147, -0.08190560100079508, -0.0068262403117977325, 0.010697242164782884, 0.007601193045151765]
    # problems/consistent/max-decay-collocated-30Nm.yaml: the gimbal angle
    # and its rate only (the motor's own encoder), commit 0f97ed6.
    - name: consistent-max-decay-collocated-30Nm
      designed_on: consistent
      units: report
      values: [0, 0, 6.567059194034644e-05, 0, 0, 0, 0.002994966770596132, 0]
