# The system on the finite-element mast, open loop, case 2: the gimbal blocked by a spring lambda3 = lambda4
# (section 4.4), at the final pitch angle: its lowest modes beside both 4-DOF variants'.
name: fe/modes-blocked
kind: fe_modes
variant: consistent
plots: true
model:
  gimbal:
    stiffness_Nm_per_rad: 7.1442e4
fe_modes:
  pitch_angle_deg: 90
  mesh: {elements: 200}
  modes: 60
  convergence_modes: 10
  cantilever_check: false
