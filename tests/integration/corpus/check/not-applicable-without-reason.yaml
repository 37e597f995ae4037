# One mistake: 5.3.7 Angle storage is marked not applicable but gives no reason.
gyro:
  mode: open-loop
  output: analog
requirements:
  angle_storage:
    applicable: false
