# Case 3 of section 4.4: servo motor on short circuit (D = 2.0e3 Nm s/rad).
name: report-1992/modes-damped
kind: modes
variant: report-1992
description: >
  Case 3 of section 4.4: servo motor on short circuit (D = 2.0e3 Nm s/rad); linearized at the final pitch angle, A z' = B z (4.19).
model:
  gimbal:
    damping_Nms_per_rad: 2.0e3
modes:
  pitch_angle_deg: 90
published:
  # Tolerance: one unit of the last printed digit unless a row says otherwise.
  - {quantity: "4.4.2 natural frequencies: mode 1 [rad/s]", path: /modes/0/omega_rad_s, printed: "0.0000"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [rad/s]", path: /modes/1/omega_rad_s, printed: "0.4902"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [rad/s]", path: /modes/2/omega_rad_s, printed: "1.4172"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [rad/s]", path: /modes/3/omega_rad_s, printed: "9.9126"}
  - {quantity: "4.4.2 natural frequencies: mode 1 [Hz]", path: /modes/0/frequency_hz, printed: "0.0000"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [Hz]", path: /modes/1/frequency_hz, printed: "0.0780"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [Hz]", path: /modes/2/frequency_hz, printed: "0.2256"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [Hz]", path: /modes/3/frequency_hz, printed: "1.5776"}
  - quantity: "4.4.2 complex eigenvalues: mode 2, real part [1/s]"
    path: /modes/1/eigenvalue/0
    printed: "-0.748E-2"
    check: false
    why: "an accurate eigensolver cannot reproduce the individual real parts of case 3 (design/errata.md); the imaginary parts and the sum are checked"
  - {quantity: "4.4.2 complex eigenvalues: mode 2, imaginary part [rad/s]", path: /modes/1/eigenvalue/1, printed: "0.490E0"}
  - quantity: "4.4.2 complex eigenvalues: mode 3, real part [1/s]"
    path: /modes/2/eigenvalue/0
    printed: "-0.105E-1"
    check: false
    why: "an accurate eigensolver cannot reproduce the individual real parts of case 3 (design/errata.md); the imaginary parts and the sum are checked"
  - {quantity: "4.4.2 complex eigenvalues: mode 3, imaginary part [rad/s]", path: /modes/2/eigenvalue/1, printed: "1.417E0"}
  - quantity: "4.4.2 complex eigenvalues: mode 4, real part [1/s]"
    path: /modes/3/eigenvalue/0
    printed: "-0.622E0"
    check: false
    why: "an accurate eigensolver cannot reproduce the individual real parts of case 3 (design/errata.md); the imaginary parts and the sum are checked"
  - {quantity: "4.4.2 complex eigenvalues: mode 4, imaginary part [rad/s]", path: /modes/3/eigenvalue/1, printed: "9.913E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, first eigenvalue [1/s]", path: /modes/0/eigenvalues/0/0, printed: "0.000E0"}
  - quantity: "4.4.2 complex eigenvalues: mode 1, second eigenvalue [1/s]"
    path: /modes/0/eigenvalues/1/0
    printed: "-0.589E-1"
    check: false
    why: "not reproducible with an accurate eigensolver (design/errata.md)"
  - quantity: "4.4.2 sum of all eight real parts [1/s] (from the printed ones)"
    path: /eigenvalue_real_part_sum
    printed: "-1.339"
    tolerance_rel: 1.0e-3
    why: "the sum of seven printed real parts, each rounded: their rounding errors add up to 1.2e-3 1/s"
