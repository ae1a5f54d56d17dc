kind: modes
model:
  gimbal: {stiffness_Nm_per_rad: 5, stiffness_Nm_per_rad: 0}
