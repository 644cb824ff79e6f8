kind: scenario
schema: 1
description: >
  As motor_bogie_runup, with the elastic (FFRF) bogie frame: every bogie frame (`*.bogie_frame`)
  is swapped to implementation elastic (Craig-Bampton modes from components/_data/bogie_frame.h5,
  built from components/_data/bogie_frame.flex.yaml). Locked wheelsets, maximum motor torque and a 20 Hz - 1 kHz torque
  sweep over 2 s; sensors at the yaw damper attachment point and on the gearbox housing.
model: motor_bogie_locked
loadcase: runup
swaps:
  "*.bogie_frame": elastic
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
