# Section 3.5: the open-loop pitch maneuver 0 -> 90 deg with +-30 Nm, then
# 70 s free (program IVP), on the report-1992 model.
name: report-1992/pitch-maneuver
kind: maneuver
variant: report-1992
plots: true
description: >
  Bang-bang maneuver of the antenna from 0 to 90 deg (3.1, 3.45-3.47) and 70 s
  of free vibration; nonlinear equations of motion (3.23) from the model's T, V, Q.
maneuver:
  profile: {type: bang_bang, torque_Nm: 30, angle_deg: 90}
  free_time_s: 70
  output_points: 2161
  appendix_b:                  # the report's readings of diagram 3.1 for t > tau2
    theta1_amplitude_rad: 212.0e-6
    period_s: 10.8
    # shuttle_inertia_kgm2: 8.9134e6 (I_yy, the default)
# integrator: the defaults (dop853, rtol 1e-11, atol 1e-13)
published:
  - {quantity: "3.5: antenna inertia I_A [kg m^2]", path: /rigid_inertia_kgm2, printed: "102143.4"}
  - quantity: "3.5: tau1 [s]"
    path: /tau1_s
    printed: "73.135"
    tolerance_rel: 1.0e-4
    why: "sqrt(2 I_A alpha1 / M0) = 73.1315 s; the report's 73.135 is that rounded up in its last digit (its listings' TIME0)"
  - {quantity: "3.5: tau2 [s] (the text's 142.263 is a typo)", path: /tau2_s, printed: "146.263"}
  - {quantity: "3.5 table: Theta1 at tau1 [rad]", path: /state_at/tau1/0, printed: "-1.555E-4", tolerance_rel: 0.02, why: "the report integrated in single precision with a loose absolute tolerance; the slow mast angles agree with an accurate integration to about 1 % (errata)"}
  - {quantity: "3.5 table: Theta2 at tau1 [rad]", path: /state_at/tau1/1, printed: "-2.811E-4", tolerance_rel: 0.02, why: "as Theta1"}
  # Theta3 = alpha + a vibration part of about 1 mrad: a 2 % tolerance (16 and
  # 31 mrad) would pass a sign error in that part. The budget of each row: half
  # the printed digit (5e-5 rad), plus the fast (9.94 rad/s) mode's share of
  # Theta3 at the instant, which no integration matches (the Theta4 rows are
  # unchecked for it): that mode has Theta3 = -0.688 Theta4, and the report's
  # Theta4 differs from this run's by 2.24e-4 rad at tau1 (1.54e-4 in Theta3:
  # the measured gap is 1.55e-4) and 1.02e-4 at tau2 (0.70e-4); at tau1 also
  # the report's tau1 of 73.135 s for 73.1315 s (3.5 ms at Theta3' = 0.0199
  # rad/s: 0.7e-4). Sum: 2.7e-4 at tau1, 1.2e-4 at tau2. A sign error in the
  # vibration part (+0.65 mrad at tau1, -1.83 mrad at tau2 here) leaves
  # Theta3 1.45e-3 and 3.6e-3 rad from the printed values: 4.7 and 23 times
  # these tolerances.
  - quantity: "3.5 table: Theta3 at tau1 [rad]"
    path: /state_at/tau1/2
    printed: "0.7862"
    tolerance_rel: 4.0e-4
    why: "3.1e-4 rad: half the printed digit (0.5e-4), the fast mode's share of Theta3 (-0.688 x the Theta4 gap of 2.24e-4 = 1.54e-4) and tau1 printed 3.5 ms late (0.7e-4); measured gap 1.55e-4"
  - {quantity: "3.5 table: Theta1 at tau2 [rad]", path: /state_at/tau2/0, printed: "2.053E-4", tolerance_rel: 0.02, why: "as Theta1"}
  - {quantity: "3.5 table: Theta2 at tau2 [rad]", path: /state_at/tau2/1, printed: "4.311E-4", tolerance_rel: 0.02, why: "as Theta1"}
  - quantity: "3.5 table: Theta3 at tau2 [rad]"
    path: /state_at/tau2/2
    printed: "1.5690"
    tolerance_rel: 1.0e-4
    why: "1.57e-4 rad: half the printed digit (0.5e-4) and the fast mode's share of Theta3 (-0.688 x the Theta4 gap of 1.02e-4 = 0.70e-4); measured gap 0.31e-4, where a sign error in the vibration part (-1.83 mrad) would be 3.7e-3"
  - {quantity: "3.5 table: Theta4 at tau1 [rad]", path: /state_at/tau1/3, printed: "-6.458E-4", check: false, why: "fast antenna mode at an instant: not reproducible from a single-precision run (errata)"}
  - {quantity: "3.5 table: Theta1' at tau1 [rad/s]", path: /state_at/tau1/4, printed: "-1.199E-5", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta2' at tau1 [rad/s]", path: /state_at/tau1/5, printed: "-3.428E-5", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta3' at tau1 [rad/s]", path: /state_at/tau1/6, printed: "1.973E-2", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta4' at tau1 [rad/s]", path: /state_at/tau1/7, printed: "2.696E-3", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta4 at tau2 [rad]", path: /state_at/tau2/3, printed: "9.252E-4", check: false, why: "fast antenna mode at an instant (errata)"}
  - {quantity: "3.5 table: Theta1' at tau2 [rad/s]", path: /state_at/tau2/4, printed: "-6.438E-6", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta2' at tau2 [rad/s]", path: /state_at/tau2/5, printed: "-1.157E-4", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta3' at tau2 [rad/s]", path: /state_at/tau2/6, printed: "-6.173E-3", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: Theta4' at tau2 [rad/s]", path: /state_at/tau2/7, printed: "9.496E-3", check: false, why: "rate: fast-mode content (errata)"}
  - {quantity: "3.5 table: vibrational energy at tau1 [J]", path: /energy/vibrational_at_tau1_J, printed: "5.127E-2", check: false, why: "depends on the fast mode's phase; here T + V - 1/2 I_A alpha'^2"}
  - {quantity: "3.5 table: energy at tau2 [J]", path: /energy/at_tau2_J, printed: "1.526E-1", check: false, why: "depends on the fast mode's amplitude (errata)"}
  - quantity: "3.6: static Theta4 during the maneuver [rad]"
    path: /static/theta4_static_rad
    printed: "179.4E-6"
    check: false
    why: "(3.61) with the report's data gives 283.7 urad, and the simulated Theta4 oscillates about that value (mean -283.9 urad during acceleration); the printed 179.4 is a slip"
  - {quantity: "App. B: Shuttle rotation from the report's readings (212 urad, 10.8 s, I_yy 8.9134e6) [rad]", path: /appendix_b/shuttle_rotation_from_given_readings_rad, printed: "131E-6"}
  - quantity: "App. B: Shuttle rotation from the simulated Theta1 after tau2 [rad]"
    path: /appendix_b/shuttle_rotation_amplitude_rad
    printed: "131E-6"
    check: false
    why: "the simulated Theta1 after tau2 has amplitude 232 urad and period 12.85 s (mode 2: 2 pi / 0.4903 = 12.81 s) where the report read 212 urad and 10.8 s off diagram 3.1; from the simulation the rotation is 204 urad, still 0.012 deg"
  - quantity: "App. B: Theta1 amplitude after tau2, read off diagram 3.1 [rad]"
    path: /appendix_b/theta1_amplitude_after_tau2_rad
    printed: "212E-6"
    check: false
    why: "a reading of a diagram; the simulated largest |Theta1| after tau2 is 232 urad"
  - quantity: "App. B: Theta1 period after tau2, read off diagram 3.1 [s]"
    path: /appendix_b/theta1_period_after_tau2_s
    printed: "10.8"
    check: false
    why: "a reading of a diagram; the simulated mean interval of Theta1's upward zero crossings after tau2 is 12.85 s, the period of mode 2 (0.4903 rad/s)"
  - quantity: "App. B: base bending moment lambda1 Theta1,max [Nm] (approximately)"
    path: /appendix_b/base_moment_after_tau2_Nm
    printed: "400"
    check: false
    why: "the report's 400 Nm is lambda1 x 212 urad (its reading); lambda1 x the simulated 232 urad after tau2 is 434 Nm, and over the whole maneuver (252.6 urad) 472 Nm"
