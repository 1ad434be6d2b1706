# Run plan of `rosrun stride_model collect` (CollectParams, run_plan.h).
# Sweep of Section III-A: every f x every dy from sweep_dy_min to sweep_dy_max.
sweep_f: [2.5, 3.0, 3.5, 4.0, 4.5, 4.74]
sweep_dy_min: -0.12
sweep_dy_max: 0.12
sweep_dy_step: 0.02
sweep_strides: 95            # strides per sweep run after the start-up (7,900+ settled strides to train on)
# Runs whose command changes every few strides, at seeded random points of the domain.
random_runs: 22
random_strides: 80
segment_min_strides: 2
segment_max_strides: 5
startup_strides: 4           # flagged start-up strides at the beginning of every run
seed: 7
f_min: 2.5
f_max: 4.74
dy_min: -0.12
dy_max: 0.12
