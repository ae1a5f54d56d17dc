# Case 2 of section 4.4: gimbal blocked by a spring lambda3 = lambda4.
name: report-1992/modes-blocked
kind: modes
variant: report-1992
description: >
  Case 2 of section 4.4: gimbal blocked by a spring lambda3 = lambda4; linearized at the final pitch angle, A z' = B z (4.19).
model:
  gimbal:
    stiffness_Nm_per_rad: 7.1442e4
modes:
  pitch_angle_deg: 90
published:
  # Tolerance: one unit of the last printed digit unless a row says otherwise.
  - {quantity: "4.4.2 natural frequencies: mode 1 [rad/s]", path: /modes/0/omega_rad_s, printed: "0.3979"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [rad/s]", path: /modes/1/omega_rad_s, printed: "0.8120"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [rad/s]", path: /modes/2/omega_rad_s, printed: "1.4803"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [rad/s]", path: /modes/3/omega_rad_s, printed: "12.075"}
  - {quantity: "4.4.2 natural frequencies: mode 1 [Hz]", path: /modes/0/frequency_hz, printed: "0.0633"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [Hz]", path: /modes/1/frequency_hz, printed: "0.1292"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [Hz]", path: /modes/2/frequency_hz, printed: "0.2356"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [Hz]", path: /modes/3/frequency_hz, printed: "1.9218"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, real part [1/s]", path: /modes/0/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, imaginary part [rad/s]", path: /modes/0/eigenvalue/1, printed: "0.398E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 2, real part [1/s]", path: /modes/1/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 2, imaginary part [rad/s]", path: /modes/1/eigenvalue/1, printed: "0.812E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 3, real part [1/s]", path: /modes/2/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 3, imaginary part [rad/s]", path: /modes/2/eigenvalue/1, printed: "1.480E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 4, real part [1/s]", path: /modes/3/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 4, imaginary part [rad/s]", path: /modes/3/eigenvalue/1, printed: "1.207E1"}
