# Case 2 of section 4.4: gimbal blocked by a spring lambda3 = lambda4.
name: consistent/modes-blocked
kind: modes
variant: consistent
description: >
  Case 2 of section 4.4: gimbal blocked by a spring lambda3 = lambda4; linearized at the final pitch angle, A z' = B z (4.19).
model:
  gimbal:
    stiffness_Nm_per_rad: 7.1442e4
modes:
  pitch_angle_deg: 90
