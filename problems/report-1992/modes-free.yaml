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
  # 4.4.2 complex eigenvectors, displacement part, scaled as EIGEN prints them (largest component of the
  # 8-vector = 1); the printed part (real or imaginary) of each component.
  - {quantity: "4.4.2 eigenvector: mode 1, Theta1 (real part)", path: /modes/0/eigenvector/0/0, printed: "0.000E0"}
  - {quantity: "4.4.2 eigenvector: mode 1, Theta2 (real part)", path: /modes/0/eigenvector/1/0, printed: "0.000E0"}
  - {quantity: "4.4.2 eigenvector: mode 1, Theta3 (real part)", path: /modes/0/eigenvector/2/0, printed: "1.000E0"}
  - {quantity: "4.4.2 eigenvector: mode 1, Theta4 (real part)", path: /modes/0/eigenvector/3/0, printed: "0.000E0"}
  - quantity: "4.4.2 eigenvector: mode 2, Theta1 (real part)"
    path: /modes/1/eigenvector/0/0
    printed: "0.925E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta2 (real part)"
    path: /modes/1/eigenvector/1/0
    printed: "-0.210E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta3 (real part)"
    path: /modes/1/eigenvector/2/0
    printed: "1.000E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 2, Theta4 (real part)"
    path: /modes/1/eigenvector/3/0
    printed: "0.107E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta1 (imaginary part)"
    path: /modes/2/eigenvector/0/1
    printed: "0.159E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta2 (imaginary part)"
    path: /modes/2/eigenvector/1/1
    printed: "-0.439E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta3 (imaginary part)"
    path: /modes/2/eigenvector/2/1
    printed: "-0.699E0"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 3, Theta4 (imaginary part)"
    path: /modes/2/eigenvector/3/1
    printed: "-0.124E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta1 (imaginary part)"
    path: /modes/3/eigenvector/0/1
    printed: "-0.112E-3"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta2 (imaginary part)"
    path: /modes/3/eigenvector/1/1
    printed: "-0.610E-5"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta3 (imaginary part)"
    path: /modes/3/eigenvector/2/1
    printed: "0.285E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
  - quantity: "4.4.2 eigenvector: mode 4, Theta4 (imaginary part)"
    path: /modes/3/eigenvector/3/1
    printed: "-0.654E-1"
    check: false
    why: "not reproducible: the printed vectors belong to another run. For any eigenvector of (4.19) |velocity / displacement| = |lambda|; the printed vectors of modes 2-4 have 0.492, 1.43 and 15.3 rad/s against the printed eigenvalues 0.4903, 1.4172, 9.9362, and on the listing's M, K they leave |(K - omega^2 M) phi| / |K phi| = 0.78, 0.42, 121 (design/errata.md)"
