# The system on the finite-element mast, open loop, case 3: the motor on short circuit, a damper D = 2000 Nm s/rad
# (section 4.4), at the final pitch angle: its lowest modes beside both 4-DOF variants'.
name: fe/modes-damped
kind: fe_modes
variant: consistent
plots: true
model:
  gimbal:
    damping_Nms_per_rad: 2.0e3
fe_modes:
  pitch_angle_deg: 90
  mesh: {elements: 200}
  modes: 60
  convergence_modes: 10
  cantilever_check: false
