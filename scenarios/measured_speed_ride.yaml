kind: scenario
schema: 1
description: >
  The regional EMU (model emu) along the speed-time profile of loadcase measured_speed_profile
  (loadcases/_data/measured_speed_profile.csv, synthetic: to 61 km/h, coast, brake to 40 km/h
  in 60 s), both motors swapped to speed control. t_end is 10 s (standstill, the jerk and the
  first 15 km/h); the whole profile is `modelkit run scenarios/measured_speed_ride.yaml
  --t-end 60s` (slow: about 10 s of wall time per simulated second on 2 cores near standstill
  for accel_ride, so an hour or more). Another record: `--set 'speed_profile=...'` does not
  take a file from the command line; copy the loadcase or override speed_profile in a scenario
  (a CSV path relative to the scenario file).
model: emu
loadcase: measured_speed_profile
swaps:
  "*.motor": speed_controlled
solver:
  method: gen-alpha
  t_end: 10 s
  step: 30.517578125 us  # 1/32768 s, four steps per output sample: frequency error of the integrator -0.3 % at 1 kHz, -1.3 % at 2 kHz (docs/solver-accuracy.md)
  rtol: 1e-3  # Newton: adds at most 0.5 dB to a band level, the step's own error is 0.9-1.8 dB above 800 Hz (docs/solver-accuracy.md)
  output_rate: 8192 Hz
  rho_inf: 0.8
  initial: rest  # as accel_ride: the vehicle is free along the track, the preloaded springs start it close to its static position
outputs:
  sensors:
    yaw_damper_left:
      marker: yaw_damper_left
      frame: global
      quantities: [acceleration]
    housing_1:
      marker: housing_1
      frame: global
      quantities: [acceleration]
    car_floor:
      marker: train_speed_point
      frame: global
      quantities: [position, velocity]
  forces: ["*.contact_*", "*.airgap", "*.yaw_damper_*", "*.air_spring_*", "*.traction_link_*", "train_mass.*"]
  bodies: ["car.car_body.*", "train_mass.*", "car.motor_bogie.bogie_frame.*", "car.motor_bogie.wheelset_*", "car.motor_bogie.drive_unit_*.housing.*"]
