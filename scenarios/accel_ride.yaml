kind: scenario
schema: 1
description: >
  The flagship: the regional EMU (model emu: the motor car in detail, the rest of the train as a
  lumped mass) accelerates from rest to 80 km/h and holds it (loadcase accel_ride_80kmh), both
  motors swapped to speed control. Sensors at the yaw-damper attachment point of the motor-bogie
  frame (seed 000's measurement point, three directions) and at 11 more points (the other yaw
  damper, the air-spring and primary-spring seats, both lower drive mounts, both gearbox housings);
  the forces of every element between car body and bogies. t_end by hand: the tractive effort 2 x 2.53 kN m x i / r = 66.3 kN (adhesion limit of
  the loadcase) accelerates m_eff = 99.8 t + 3.6 t of spinning parts (4 wheelsets, 2 rotors x
  i^2, the gear shafts, over r^2) at 0.63 m/s^2 to the motors' corner speed (500 kW / 2.53 kN m:
  54 km/h) at 24.3 s; at 1 MW (minus Davis) the train reaches 99 % of 80 km/h at 38.6 s (the ODE
  m_eff v' = min(F_max, P / v) - R(v)); then the speed loop settles. Measured: 99 % of 80 km/h
  at 38.7 s; the whole ride 94-105 s of wall time on 2 cores (178 DOF, 1 474 560 steps; `/solver` of
  the result shows the progress per chunk); with the frame and both housings elastic (`modelkit run
  accel_ride_elastic_frame --impl '*.housing=elastic'`, 496 DOF) 157-200 s. Detail studies by swap: accel_ride_elastic_frame,
  accel_ride_tapered (`base: accel_ride`).
model: emu
loadcase: accel_ride_80kmh
swaps:
  "*.motor": speed_controlled
solver:
  method: gen-alpha
  t_end: 45 s  # 80 km/h at about 39 s, then held
  step: 30.517578125 us  # 1/32768 s, four steps per output sample: frequency error of the integrator -0.3 % at 1 kHz, -1.3 % at 2 kHz (docs/solver-accuracy.md)
  rtol: 1e-3  # Newton: adds at most 0.5 dB to a band level, the step's own error is 0.9-1.8 dB above 800 Hz (docs/solver-accuracy.md)
  output_rate: 8192 Hz
  rho_inf: 0.8
  initial: rest  # no static equilibrium: the vehicle is free along x, y and in yaw on the rails (no flange contact or conicity, creep forces need motion) and the rotors sit in their bearing clearance; the preloaded springs start the car close to its static position
outputs:
  # seed 000, 4: the yaw-damper attachment point on the motor-bogie frame (three directions) and
  # 11 more measurement points on the frame and the drive units; the car floor for the speed
  sensors:
    yaw_damper_left: {marker: yaw_damper_left, quantities: [acceleration]}
    yaw_damper_right: {marker: car.motor_bogie.yaw_damper_right, quantities: [acceleration]}
    secondary_seat_left: {marker: car.motor_bogie.secondary_seat_left, quantities: [acceleration]}
    secondary_seat_right: {marker: car.motor_bogie.secondary_seat_right, quantities: [acceleration]}
    primary_seat_1_left: {marker: car.motor_bogie.bogie_frame.primary_seat_1_left, quantities: [acceleration]}
    primary_seat_1_right: {marker: car.motor_bogie.bogie_frame.primary_seat_1_right, quantities: [acceleration]}
    primary_seat_2_left: {marker: car.motor_bogie.bogie_frame.primary_seat_2_left, quantities: [acceleration]}
    primary_seat_2_right: {marker: car.motor_bogie.bogie_frame.primary_seat_2_right, quantities: [acceleration]}
    drive_mount_1: {marker: car.motor_bogie.bogie_frame.drive_mount_1_lower, quantities: [acceleration]}
    drive_mount_2: {marker: car.motor_bogie.bogie_frame.drive_mount_2_lower, quantities: [acceleration]}
    housing_1: {marker: housing_1, quantities: [acceleration]}
    housing_2: {marker: car.motor_bogie.housing_2, quantities: [acceleration]}
    car_floor: {marker: train_speed_point, quantities: [position, velocity]}
  # every element between the car body and the bogies (the car-body interface: with the 36 t car
  # body these are the blocked forces of the bogie above the suspension modes, seed 000, 5.2), the
  # wheel-rail contacts, the air gaps and the train mass
  forces: ["car.air_spring_*", "car.vertical_damper_*", "car.lateral_damper_*", "car.yaw_damper_*",
           "car.traction_link_*", "car.anti_roll_bar_*", "car.lateral_stop_*", "*.contact_*", "*.airgap",
           "train_mass.*"]
  # the motions the ride's analyses read; "*" everywhere would write ~40 MB per simulated second
  bodies: ["car.car_body.*", "train_mass.*", "car.motor_bogie.bogie_frame.*", "car.motor_bogie.wheelset_*",
           "car.motor_bogie.drive_unit_*.housing.*"]
