kind: loadcase
schema: 1
description: >
  The e-powertrain on a bench at motor_torque (seed 004: 150 N m), the operating point of the modal
  analyses: a brake torque on the output flange takes the motor torque through the overall ratio (both
  switched on together over ramp_time, so that they balance at every instant and the gears and bearings
  carry the operating load), and a dynamometer at output_speed holds the output flange through the
  bench side shaft. The torques balance, so the side shaft carries no operating torque and a virtual EM
  spring between rotor and stator is not preloaded either; its torsional stiffness fixes the angle of
  the drive line, which a nearly free side shaft would leave to parasitic torques (the gear meshes'
  0.1 % lever-arm imbalance wound a 1 N m/rad coupling by more than a radian). A modal analysis'
  `at: static` is the loaded standstill.
parameters:
  motor_torque:
    unit: N*m
    default: 150
    min: 0
    description: motor torque of seed 004's operating points
  output_speed:
    unit: rpm
    default: 0
    min: 0
    description: dynamometer speed (577 rpm is 5000 rpm of the motor in first speed)
  ramp_time:
    unit: s
    default: 20 ms
    min: 0.001
    description: switch-on of the motor and brake torques (the motor's torque_ramp_time is the same)
instances:
  dynamometer:
    component: dynamometer
    position: [0.30196, 0.29, 0]
    rotation: [-90, 0, 0]
    description: load machine on the output flange, axis along +y
  side_shaft:
    component: shaft_coupling
    description: the output's connection to the dynamometer, the bench side shaft
    parameters:
      radial_stiffness: 50 kN/mm
      axial_stiffness: 20 kN/mm
      tilt_stiffness: 5 kN*m/rad
      # engineering estimate: a 30 mm steel side shaft of 1.27 m, G I_p / L = 80 GPa * 7.95e-8 m^4 / 1.27 m
      torsional_stiffness: 5 kN*m/rad
connections:
  side_shaft.a: output_flange
  side_shaft.b: dynamometer.flange
overrides:
  "motor.max_torque": "=motor_torque"
  "motor.torque_ramp_time": "=ramp_time"
gravity: [0, 0, "-9.80665 m/s^2"]
excitations:
  brake:
    type: torque
    marker: output_flange
    description: load of the bench on the output flange, motor_torque times the overall ratio, against the motor
    parameters:
      direction: [0, -1, 0]
      waveform: constant
      offset: "=motor_torque * stage_1_teeth_wheel / stage_1_teeth_pinion * final_teeth_wheel / final_teeth_pinion"
      ramp_time: "=ramp_time"
  dynamometer_speed:
    type: prescribed_rotation
    marker: dynamometer.flange
    description: the dynamometer turns at output_speed
    parameters:
      axis: [0, 1, 0]
      speed: "=output_speed"
