# Section 2.2 on the finite-element mast: table 2.2 and the crossover points
# from 20 cubic Hermite elements (fe/beam.h), an independent route to the
# frequency equation (2.8) that identify-mast.yaml solves.
name: report-1992/fe-cantilever
kind: fe_modes
variant: report-1992
description: >
  The cantilever of section 2.2 (EI = 32.39e6 Nm^2, m1 for the first mode, m2
  for the second, the tip mass M0 and inertia Ip) on 20 Euler-Bernoulli
  elements, lowest modes by shift-invert Lanczos on a CHOLMOD factor. The
  mesh error of the second mode at 20 elements is about 1e-6 relative, three
  orders below the printed digits (cantilever.convergence in the summary).
fe_modes:
  mesh: {elements: 20}
  modes: 4
  convergence_modes: 4
  cantilever_check: true
published:
  # Tolerance: one unit of the last printed digit unless a row says otherwise.
  - {quantity: "2.2 table (FE, 20 elements): M0=0, I=0, omega1 [rad/s]", path: /cantilever/cases/0/omega_rad_s/0, printed: "1.294"}
  - {quantity: "2.2 table (FE, 20 elements): M0=0, I=0, omega2 [rad/s]", path: /cantilever/cases/0/omega_rad_s/1, printed: "9.022"}
  - {quantity: "2.2 table (FE, 20 elements): M0 only, omega1 [rad/s]", path: /cantilever/cases/1/omega_rad_s/0, printed: "0.905"}
  - {quantity: "2.2 table (FE, 20 elements): M0 only, omega2 [rad/s]", path: /cantilever/cases/1/omega_rad_s/1, printed: "7.162"}
  - {quantity: "2.2 table (FE, 20 elements): Ip only, omega1 [rad/s]", path: /cantilever/cases/2/omega_rad_s/0, printed: "1.291"}
  - {quantity: "2.2 table (FE, 20 elements): Ip only, omega2 [rad/s]", path: /cantilever/cases/2/omega_rad_s/1, printed: "8.664"}
  - {quantity: "2.2 table (FE, 20 elements): M0 and Ip, omega1 [rad/s]", path: /cantilever/cases/3/omega_rad_s/0, printed: "0.904"}
  - {quantity: "2.2 table (FE, 20 elements): M0 and Ip, omega2 [rad/s]", path: /cantilever/cases/3/omega_rad_s/1, printed: "7.001"}
  - {quantity: "2.2 (FE, 20 elements): crossover, second mode, with tip [x/L]", path: /cantilever/crossover_x_over_L, printed: "0.9029"}
  - {quantity: "2.2 (FE, 20 elements): crossover, second mode, bare [x/L]", path: /cantilever/crossover_bare_x_over_L, printed: "0.783"}
