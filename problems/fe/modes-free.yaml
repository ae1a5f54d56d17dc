# The system on the finite-element mast, open loop, case 1: the free gimbal
# (section 4.4), at the final pitch angle: its lowest modes beside both 4-DOF variants'.
name: fe/modes-free
kind: fe_modes
variant: consistent
plots: true
fe_modes:
  pitch_angle_deg: 90
  mesh: {elements: 200}
  modes: 60
  convergence_modes: 10
  cantilever_check: false
