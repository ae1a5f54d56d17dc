#--set model.gimbal={stiffness_Nm_per_rad: 5}
#--set modes.pitch_angle_deg=45
# Case 1 of section 4.4: free gimbal hinge (lambda3 = 0, D = 0).
name: report-1992/modes-free
kind: modes
variant: report-1992
description: >
  Case 1 of section 4.4: free gimbal hinge (lambda3 = 0, D = 0); linearized at the final pitch angle, A z' = B z (4.19).
modes:
  pitch_angle_deg: 90
published:
  # Tolerance: one unit of the last printed digit unless a row says otherwise.
  - {quantity: "4.4.2 natural frequencies: mode 1 [rad/s]", path: /modes/0/omega_rad_s, printed: "0.0000"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [rad/s]", path: /modes/1/omega_rad_s, printed: "0.4903"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [rad/s]", path: /modes/2/omega_rad_s, printed: "1.4172"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [rad/s]", path: /modes/3/omega_rad_s, printed: "9.9362"}
  - {quantity: "4.4.2 natural frequencies: mode 1 [Hz]", path: /modes/0/frequency_hz, printed: "0.0000"}
  - {quantity: "4.4.2 natural frequencies: mode 2 [Hz]", path: /modes/1/frequency_hz, printed: "0.0780"}
  - {quantity: "4.4.2 natural frequencies: mode 3 [Hz]", path: /modes/2/frequency_hz, printed: "0.2256"}
  - {quantity: "4.4.2 natural frequencies: mode 4 [Hz]", path: /modes/3/frequency_hz, printed: "1.5814"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, real part [1/s]", path: /modes/0/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, imaginary part [rad/s]", path: /modes/0/eigenvalue/1, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 2, real part [1/s]", path: /modes/1/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 2, imaginary part [rad/s]", path: /modes/1/eigenvalue/1, printed: "0.490E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 3, real part [1/s]", path: /modes/2/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 3, imaginary part [rad/s]", path: /modes/2/eigenvalue/1, printed: "1.417E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 4, real part [1/s]", path: /modes/3/eigenvalue/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 4, imaginary part [rad/s]", path: /modes/3/eigenvalue/1, printed: "9.936E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, second eigenvalue, real [1/s]", path: /modes/0/eigenvalues/1/0, printed: "0.000E0"}
  - {quantity: "4.4.2 complex eigenvalues: mode 1, second eigenvalue, imag [rad/s]", path: /modes/0/eigenvalues/1/1, printed: "0.000E0"}
