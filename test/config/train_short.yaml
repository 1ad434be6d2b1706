# Training parameters for the retraining test: the defaults of stride_model's train.yaml with 15 epochs at most.
train_fraction: 0.70          # random 70/15/15 split of the strides (seeded)
validation_fraction: 0.15
seed: 1                       # split and weight initialisation; --seed overrides
max_epochs: 15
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
