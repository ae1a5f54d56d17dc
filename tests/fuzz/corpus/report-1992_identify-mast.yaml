# Section 2.2-2.3: the cantilever idealisation of the astro-mast and the
# identification of its double-pendulum model.
name: report-1992/identify-mast
kind: identify
description: >
  Cantilever with tip mass and rotary inertia (2.8, 2.9), the table of
  section 2.2, and lambda1, lambda2, R of the double pendulum (2.36-2.42).
identify:
  # mast_data: the NASA data of section 2.2 are the defaults.
  # The report solves the identification with its rounded constants
  # ("For the constants:" in section 2.3), so this problem does too.
  targets:
    omega1_rad_s: 0.904
    omega2_rad_s: 7.001
    crossover_x_over_L: 0.9029
  mast:
    length_m: 60.693
    mass_per_length_kg_per_m: 15.931
    tip_mass_kg: 274.58
    tip_offset_m: 3.150
published:
  # Tolerance: one unit of the last printed digit unless a row says otherwise.
  - {quantity: "2.1: tip mass M0 [kg]", path: /cantilever/tip_mass_kg, printed: "274.585"}
  - quantity: "2.4: tip inertia Ip [kg m^2]"
    path: /cantilever/tip_inertia_kgm2
    printed: "2725.777"
    check: false
    why: "I3 + I4 + m4 (b^2 - a^2) with the report's own data is 2725.960; the printed value is a slip (0.007 %)"
  - {quantity: "2.5: tip link L0 [m]", path: /cantilever/tip_offset_m, printed: "3.150"}
  - {quantity: "2.7: m1, mode 1 [kg/m]", path: /cantilever/mass_per_length_mode1_kg_per_m, printed: "17.623"}
  - {quantity: "2.7: m2, mode 2 [kg/m]", path: /cantilever/mass_per_length_mode2_kg_per_m, printed: "14.238"}
  - {quantity: "2.12: m = (m1 + m2)/2 [kg/m]", path: /cantilever/mass_per_length_mean_kg_per_m, printed: "15.931"}
  - {quantity: "2.2 table: M0=0, I=0, omega1 [rad/s]", path: /cantilever/cases/0/omega_rad_s/0, printed: "1.294"}
  - {quantity: "2.2 table: M0=0, I=0, omega2 [rad/s]", path: /cantilever/cases/0/omega_rad_s/1, printed: "9.022"}
  - {quantity: "2.2 table: M0 only, omega1 [rad/s]", path: /cantilever/cases/1/omega_rad_s/0, printed: "0.905"}
  - {quantity: "2.2 table: M0 only, omega2 [rad/s]", path: /cantilever/cases/1/omega_rad_s/1, printed: "7.162"}
  - {quantity: "2.2 table: Ip only, omega1 [rad/s]", path: /cantilever/cases/2/omega_rad_s/0, printed: "1.291"}
  - {quantity: "2.2 table: Ip only, omega2 [rad/s]", path: /cantilever/cases/2/omega_rad_s/1, printed: "8.664"}
  - {quantity: "2.2 table: M0 and Ip, omega1 [rad/s]", path: /cantilever/cases/3/omega_rad_s/0, printed: "0.904"}
  - {quantity: "2.2 table: M0 and Ip, omega2 [rad/s]", path: /cantilever/cases/3/omega_rad_s/1, printed: "7.001"}
  - {quantity: "2.2 table: M0 only, omega1 / bare [%]", path: /cantilever/cases/1/percent_of_bare/0, printed: "69.9"}
  - {quantity: "2.2 table: M0 only, omega2 / bare [%]", path: /cantilever/cases/1/percent_of_bare/1, printed: "79.4"}
  - {quantity: "2.2 table: Ip only, omega1 / bare [%]", path: /cantilever/cases/2/percent_of_bare/0, printed: "99.7"}
  - {quantity: "2.2 table: Ip only, omega2 / bare [%]", path: /cantilever/cases/2/percent_of_bare/1, printed: "96.0"}
  - {quantity: "2.2 table: M0 and Ip, omega1 / bare [%]", path: /cantilever/cases/3/percent_of_bare/0, printed: "69.9"}
  - {quantity: "2.2 table: M0 and Ip, omega2 / bare [%]", path: /cantilever/cases/3/percent_of_bare/1, printed: "77.6"}
  - {quantity: "2.2: crossover, second mode, with tip [x/L]", path: /cantilever/crossover_x_over_L, printed: "0.9029"}
  - {quantity: "2.2: crossover, second mode, bare [x/L]", path: /cantilever/crossover_bare_x_over_L, printed: "0.783"}
  - {quantity: "2.3: lambda1 [Nm/rad]", path: /mast/lambda1_Nm_per_rad, printed: "1.867e6"}
  - quantity: "2.3: lambda2 [Nm/rad] (listings; the text's 1.150e5 is a typo)"
    path: /mast/lambda2_Nm_per_rad
    printed: "1.150e6"
  - {quantity: "2.3: R = L1/L2", path: /mast/R, printed: "3.237"}
