# Training parameters of `rosrun stride_model train` (TrainingParams, training.h).
train_fraction: 0.70          # random 70/15/15 split of the strides (seeded)
validation_fraction: 0.15
seed: 1                       # split and weight initialisation; --seed overrides
settle_strides: 2             # strides after a change of command (or the start-up) left out: the gait settles
                              # over about two strides, and the planner prices those as its transition energy
                              # (fit_transients.py fits the same two strides; docs/stride_model.md)
max_epochs: 1000
max_validation_failures: 6    # early stop: validation error not below its best 6 epochs in a row
mu_initial: 1.0e-3            # Levenberg-Marquardt damping and its factors (MATLAB trainlm's)
mu_decrease: 0.1
mu_increase: 10.0
mu_max: 1.0e10
min_gradient: 1.0e-7
goal_mse: 0.0
# Control domain of Section III-A: stored in the model, samples outside it are excluded.
f_min: 2.5
f_max: 4.74
dy_min: -0.12
dy_max: 0.12
