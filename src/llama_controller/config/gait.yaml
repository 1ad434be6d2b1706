# Trot gait of LLAMA (Section II-B-2). The 11 optimised parameters and their
# bounds are Table II of the paper; dy's bounds are the control domain
# (Section III-A). A file may narrow a bound, never widen it beyond those.
# Loaded by llama_controller::loadGaitParams(); every key is required.
stroke_length:      {value: 0.156, min: 0.05,  max: 0.25}     # L_stroke [m]
nominal_leg_length: {value: 0.40,  min: 0.25,  max: 0.45}     # L_nom [m]
flight_offset:      {value: 0.169, min: 0.0,   max: 0.3}      # L_off [m], apex lift
frequency:          {value: 4.74,  min: 1.0,   max: 10.0}     # f [Hz], first stride
duty_cycle:         {value: 0.40,  min: 0.30,  max: 0.70}     # DC [-] (Table II: 40 %)
k_r:                {value: 16000, min: 10000, max: 20000}    # K_R [N/m]
k_phi:              {value: 695,   min: 100,   max: 1000}     # K_phi [N m/rad]
k_psi:              {value: 500,   min: 100,   max: 1000}     # K_psi [N m/rad]
b_r:                {value: 500,   min: 500,   max: 1000}     # B_R [N s/m]
b_phi:              {value: 13.25, min: 1,     max: 50}       # B_phi [N m s/rad]
b_psi:              {value: 49.8,  min: 1,     max: 50}       # B_psi [N m s/rad]
dy:                 {value: 0.0,   min: -0.12, max: 0.12}     # DY [-] turn gain, first stride; + turns left
startup_duration:   {value: 1.0,   min: 0.0,   max: 10.0}     # [s] standing before the first stride
# Trunk feedback, beyond the paper (its trot is open loop; 0 switches each term off). Without it the
# trot rocks sideways at low f (per-stride vy +-0.08 m/s at 2.5 Hz) and single strides do not repeat;
# docs/gait_calibration.md "Trunk feedback".
lateral_velocity_gain: {value: 0.2, min: 0.0, max: 0.5}       # [s] toes shifted sideways by this x lateral velocity
attitude_gain:      {value: 0.3,   min: 0.0,   max: 1.0}      # [-] leg length change per hip height error (roll, pitch)
attitude_damping:   {value: 0.02,  min: 0.0,   max: 0.1}      # [s] the same on the roll and pitch rates
# Turning, beyond the paper's trajectory (every toe travels L_stroke; 0 gives it): in a turn the inner toes'
# stroke is shortened so that, with the trunk's yaw rate of the last stride (at most the one DY's lateral sweep
# implies), the planted toes of a diagonal pair move with the ground instead of scrubbing; 1 = that shortening
# in full. The outer toes keep L_stroke, so forward speed falls as |omega| grows (Fig. 5b); docs/controller.md
# "Inner stroke". No effect at DY = 0.
inner_stroke_gain:  {value: 1.0,   min: 0.0,   max: 1.0}      # [-]
