kind: scenario
schema: 1
description: >
  The regional EMU (model emu) at a constant 60 km/h on irregular track (loadcase
  constant_60kmh: German low-disturbance spectrum on both rails, everything rolling from the
  start, both motors speed-controlled at i v / r), recording the suspension-element forces of
  the motor car (air springs, vertical, lateral and yaw dampers, traction links, anti-roll bars,
  lateral stops) as the metro car's scenario does (seed 002), the wheel-rail and air-gap loads,
  and the yaw-damper point of the motor-bogie frame. 2 s simulated (3 s of wall time on 2 cores
  with the kernels compiled, 1.0 Newton iterations per step).
model: emu
loadcase: constant_60kmh
swaps:
  "*.motor": speed_controlled
solver:
  method: gen-alpha
  t_end: 2 s
  step: 30.517578125 us  # 1/32768 s, four steps per output sample: frequency error of the integrator -0.3 % at 1 kHz, -1.3 % at 2 kHz (docs/solver-accuracy.md)
  rtol: 1e-3  # Newton: adds at most 0.5 dB to a band level, the step's own error is 0.9-1.8 dB above 800 Hz (docs/solver-accuracy.md)
  output_rate: 8192 Hz
  rho_inf: 0.8
  initial: rest  # rolling from the start (initial_motion); the preloaded springs start the car at its static position
outputs:
  sensors:
    yaw_damper_left:
      marker: yaw_damper_left
      frame: global
      quantities: [acceleration]
    car_floor:
      marker: train_speed_point
      frame: global
      quantities: [acceleration]
  forces: ["*.air_spring_*", "*.vertical_damper_*", "*.lateral_damper_*", "*.yaw_damper_*", "*.traction_link_*",
           "*.lateral_stop_*", "*.anti_roll_bar_*", "*.contact_*", "*.airgap", "train_mass.*"]
  bodies: ["car.car_body.*", "train_mass.*", "car.motor_bogie.bogie_frame.*", "car.motor_bogie.wheelset_*",
           "car.trailer_bogie.bogie_frame.*"]
