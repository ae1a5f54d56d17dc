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
  # 4.4.2 complex eigenvectors, displacement part, scaled as EIGEN prints them (largest component of the
  # 8-vector = 1); the printed part (real or imaginary) of each component.
  - quantity: "4.4.2 eigenvector: mode 1, Theta1 (real part)"
    path: /modes/0/eigenvector/0/0
    printed: "0.492E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 1, Theta2 (real part)"
    path: /modes/0/eigenvector/1/0
    printed: "1.000E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 1, Theta3 (real part)"
    path: /modes/0/eigenvector/2/0
    printed: "0.498E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 1, Theta4 (real part)"
    path: /modes/0/eigenvector/3/0
    printed: "0.208E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta1 (imaginary part)"
    path: /modes/1/eigenvector/0/1
    printed: "-0.155E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta2 (imaginary part)"
    path: /modes/1/eigenvector/1/1
    printed: "0.152E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta3 (imaginary part)"
    path: /modes/1/eigenvector/2/1
    printed: "-0.886E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta4 (imaginary part)"
    path: /modes/1/eigenvector/3/1
    printed: "-0.374E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta1 (imaginary part)"
    path: /modes/2/eigenvector/0/1
    printed: "0.625E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta2 (imaginary part)"
    path: /modes/2/eigenvector/1/1
    printed: "0.214E-2"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta3 (imaginary part)"
    path: /modes/2/eigenvector/2/1
    printed: "-0.522E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta4 (imaginary part)"
    path: /modes/2/eigenvector/3/1
    printed: "-0.236E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta1 (imaginary part)"
    path: /modes/3/eigenvector/0/1
    printed: "-0.123E-3"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta2 (imaginary part)"
    path: /modes/3/eigenvector/1/1
    printed: "-0.119E-4"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta3 (imaginary part)"
    path: /modes/3/eigenvector/2/1
    printed: "0.265E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta4 (imaginary part)"
    path: /modes/3/eigenvector/3/1
    printed: "-0.599E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. Their |velocity / displacement| ratios are 0.431, 1.13, 1.92, 16.7 rad/s against the printed eigenvalues 0.3979, 0.8120, 1.4803, 12.075, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.09, 0.46, 1.56, 161 (design/errata.md)"
