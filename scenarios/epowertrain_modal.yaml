kind: scenario
schema: 1
description: >
  Seed 004's modal analysis without EM stiffness: the e-powertrain on the bench at 150 N m (the
  static equilibrium of the loaded standstill: the brake takes the motor torque, gears and bearings
  carry it; the gyroscopic terms of the speed are left out) with the machine whose air-gap torque does not depend on the rotor angle
  (implementation pmsm, as in seed 004's linearised model) and no virtual EM spring. Response point:
  the out-of-plane acceleration of the inverter cover per unit motor torque (rotor to stator).
  Scenario epowertrain_modal_em differs by one swap (em_spring: torsional).
model: epowertrain
loadcase: epowertrain_bench
swaps:
  motor: pmsm
solver:
  method: gen-alpha
  t_end: 0.3 s
  step: 30.517578125 us  # 1/32768 s
  output_rate: 8192 Hz
  rho_inf: 0.8
  initial: rest
analysis:
  type: modal
  at: static  # the loaded standstill: motor torque and brake at their full value (no switch-on ramp)
  fmin: 100 Hz
  fmax: 2 kHz
  df: 1 Hz
  inputs:
    motor_torque: {marker: rotor_airgap, reference: stator, quantity: torque, direction: [0, 1, 0]}
  outputs:
    inverter_cover_z: {marker: inverter_cover, quantity: acceleration, direction: [0, 0, 1]}
