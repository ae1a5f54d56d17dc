# Case 1 of section 4.4: free gimbal hinge (lambda3 = 0, D = 0).
name: consistent/modes-free
kind: modes
variant: consistent
description: >
  Case 1 of section 4.4: free gimbal hinge (lambda3 = 0, D = 0); linearized at the final pitch angle, A z' = B z (4.19).
modes:
  pitch_angle_deg: 90
