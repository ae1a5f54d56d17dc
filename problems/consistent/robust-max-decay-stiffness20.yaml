# One gain vector for the consistent model with +-20 % on the mast's two
# springs and the dish spring (lambda1, lambda2, lambda4): the fastest decay
# of the nominal model such that every member of the box stays stable and
# inside the 30 Nm limit from its own post-maneuver state. The worst case of
# the decay itself is not the objective: on a surface inside this box the
# 7 rad/s mode has a node at the gimbal (no gain vector moves it;
# design/robust.md, "Why not the worst-case decay"), so that worst case is 0
# for every controller.
name: consistent/robust-max-decay-stiffness20
kind: design
variant: consistent
plots: true
design:
  method: max_decay
  solver: LD_SLSQP
  max_torque_Nm: 30
  starts: 8
verification:
  initial_state: own_maneuver   # the nominal's; every member flies its own maneuver (robust.member_state)
uncertainty:
  sampling: corners              # the design set starts with the nominal and the 8 corners
  parameters:
    mast:
      base_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}    # lambda1
      joint_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}   # lambda2
    antenna:
      dish_stiffness_Nm_per_rad: {factor: [0.8, 1.2]}    # lambda4
# Every member flies its own maneuver (10,000 search members, 10,000 check
# members, about 0.1 s each): rtol 1e-9 is ample for a post-maneuver state.
integrator: {rtol: 1.0e-9, atol: 1.0e-11}
robust:
  objective: nominal             # the nominal's decay; the other members: stable, |u| <= 30 Nm
  member_state: own_maneuver
  refinement: {iterations: 40, search_samples: 10000, members_per_iteration: 4, local_evaluations: 40, tolerance: 1.0e-3, starts: 4}
  check: {samples: 10000, seed: 2}
