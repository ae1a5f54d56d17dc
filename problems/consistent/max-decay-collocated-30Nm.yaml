# The fastest decay inside 30 Nm with the gimbal's own signals only: the
# angle of the dish relative to the mast top (th3 - alpha, the motor's
# encoder) and its rate; no mast or dish-bending measurement. Consistent
# model, from its own simulated post-maneuver state. The one optimized
# design of design/gain-design.md that is stable on the FE mast.
name: consistent/max-decay-collocated-30Nm
kind: design
variant: consistent
plots: true
design:
  method: max_decay
  solver: LD_SLSQP
  controller: measured_states
  measured_states: [th3_minus_alpha_rad, th3_rate_rad_s]
  max_torque_Nm: 30          # the limit
  horizon_s: 120             # torque samples on [0, T]
  samples: 2401              # 0.05 s apart; the re-check looks 10 times finer
verification:
  initial_state: own_maneuver
  horizon_s: 120
  saturation_Nm: 30
