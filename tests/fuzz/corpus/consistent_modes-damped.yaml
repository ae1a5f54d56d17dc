# Case 3 of section 4.4: servo motor on short circuit (D = 2.0e3 Nm s/rad).
name: consistent/modes-damped
kind: modes
variant: consistent
description: >
  Case 3 of section 4.4: servo motor on short circuit (D = 2.0e3 Nm s/rad); linearized at the final pitch angle, A z' = B z (4.19).
model:
  gimbal:
    damping_Nms_per_rad: 2.0e3
modes:
  pitch_angle_deg: 90
