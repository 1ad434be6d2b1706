# DC motor model of the paper's Table I (Eq. 3 torque-speed line, Eq. 4 power).
# Motor-side quantities; joint torque = gear_ratio * motor torque,
# joint speed = motor speed / gear_ratio. All 12 joints use the same motor.
stall_torque: 26.667        # T_stall [N*m]
no_load_speed_rpm: 997.5    # W_NL [rpm]
gear_ratio: 5.25            # GR [-]
torque_constant: 1.95       # K_t [N*m/A]
winding_resistance: 10.8    # R_m [ohm]
# Regeneration rule (docs/simulator.md): false = a motor's negative electrical power
# (braking) is clipped to zero per motor; the drives do not recover energy.
regeneration: false
