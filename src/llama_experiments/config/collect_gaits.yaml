# Run plan of `rosrun llama_experiments collect --config collect_gaits.yaml` (CollectParams, run_plan.h):
# the data of the turn's and the sidestep's stride models (train --gait turn|sidestep) and of the
# energies of switching between gaits (fit_transients.py). docs/gaits.md "Stride models".
gaits: [turn, sidestep]          # swept: every f x 13 values evenly over the gait's domain
random_gaits: [trot, turn, sidestep]  # the random runs switch between all three
sweep_f: [2.5, 3.0, 3.5, 4.0, 4.5, 4.74]
sweep_strides: 60                # strides per sweep run after the start-up
random_runs: 40
random_strides: 80
segment_min_strides: 3           # a command is held at least this long: 2 settling strides, 1 settled
segment_max_strides: 6
startup_strides: 4
seed: 11
f_min: 2.5
f_max: 4.74
dy_min: -0.12
dy_max: 0.12
yaw_min: -0.30                   # the controller's control domain (llama_controller::kControlDomain)
yaw_max: 0.30
lateral_min: -0.08
lateral_max: 0.08
