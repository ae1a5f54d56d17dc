# One gain vector for both 4-DOF models: the consistent model (derived in
# code) and the report-1992 model (the listings, with their slips), each with
# its own input direction b and its own post-maneuver state, both inside the
# 30 Nm limit. Does one exist? The report's EIGOP gains are unstable on the
# consistent model (Re lambda = +1.36 1/s) and the consistent model's on the
# report-1992 model (+1.00 1/s).
name: robust/both-variants
kind: design
variant: consistent
plots: true
design:
  method: max_decay
  solver: LD_SLSQP
  max_torque_Nm: 30
  starts: 16
verification:
  initial_state: own_maneuver
models:
  - name: report-1992
    variant: report-1992
robust:
  objective: worst_case       # the slower of the two models' decay
  member_state: own_maneuver
