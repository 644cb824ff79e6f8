kind: scenario
schema: 1
description: >
  Motor bogie with rigid frame, locked wheelsets, maximum motor torque and a 20 Hz - 1 kHz
  torque sweep over 2 s (loadcase runup). Sensors at the yaw damper attachment point (the
  measurement point of seed 000, figures 2-4) and on the gearbox housing.
model: motor_bogie_locked
loadcase: runup
solver:
  method: gen-alpha
  t_end: 2 s
  step: 30.517578125 us  # 1/32768 s, four steps per output sample: frequency error of the integrator -0.3 % at 1 kHz, -1.3 % at 2 kHz (docs/solver-accuracy.md)
  output_rate: 8192 Hz
  rho_inf: 0.8
  initial: rest
outputs:
  sensors:
    yaw_damper_left:
      marker: bogie_frame.yaw_damper_left
      frame: global
      quantities: [acceleration]
    housing_1:
      marker: drive_unit_1.housing.measurement_point
      frame: global
      quantities: [acceleration]
    housing_1_on_frame:
      marker: drive_unit_1.housing.measurement_point
      frame: bogie_frame.frame
      quantities: [position, velocity]
  forces: ["*"]
  bodies: ["*"]
