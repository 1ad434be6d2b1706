# Best gait found by gait_optimize (NLopt LN_NELDERMEAD, cost Eq. 5 by simulation).
# Start: /tmp/ws_gait/sinstall/llama_controller/share/llama_controller/config/gait.yaml; 236 evaluations of 10 s runs; stop: simplex converged (xtol).
# Cost 0.00372339 (start 0.0563804), V 5.50482 m/s, max yaw 0.0248121 rad, P 4148.37 W.
stroke_length: {value: 0.2478993452376178, min: 0.05, max: 0.25}
nominal_leg_length: {value: 0.40878428247073095, min: 0.25, max: 0.45}
flight_offset: {value: 0.2728471737585554, min: 0, max: 0.3}
frequency: {value: 9.197210333231947, min: 1, max: 10}
duty_cycle: {value: 0.34032406518728087, min: 0.3, max: 0.7}
k_r: {value: 19985.049772495506, min: 10000, max: 20000}
k_phi: {value: 996.9985774751012, min: 100, max: 1000}
k_psi: {value: 805.2706739077863, min: 100, max: 1000}
b_r: {value: 555.0701992162435, min: 500, max: 1000}
b_phi: {value: 23.482034959469875, min: 1, max: 50}
b_psi: {value: 47.45805237497216, min: 1, max: 50}
dy: {value: 0, min: -0.12, max: 0.12}
startup_duration: {value: 1, min: 0, max: 10}
# The optimiser ran on the open-loop trot (before the trunk feedback): these keep it open loop.
lateral_velocity_gain: {value: 0, min: 0, max: 0.5}
attitude_gain: {value: 0, min: 0, max: 1}
attitude_damping: {value: 0, min: 0, max: 0.1}
# ... and on the paper's trajectory (every toe's stroke L_stroke in turns as well; the optimum is straight).
inner_stroke_gain: {value: 0, min: 0, max: 1}
