# A small `collect` plan for the retraining test (stride_model's CollectParams): 2 x 3 constant
# commands of 20 strides, no random runs.
sweep_f: [3.0, 4.0]
sweep_dy_min: -0.04
sweep_dy_max: 0.04
sweep_dy_step: 0.04
sweep_strides: 20
random_runs: 0
random_strides: 20
segment_min_strides: 2
segment_max_strides: 5
startup_strides: 3
seed: 7
f_min: 2.5
f_max: 4.74
dy_min: -0.12
dy_max: 0.12
