# Twist -> gait command coefficients of twist_to_gait (llama_controller/twist_gait.h, docs/teleop.md).
# Each gait's steady response on open ground, fitted over its sweep (30 s runs, every f and parameter
# of the control domain); the fits and their spread are in docs/teleop.md.
#   trot:     rosrun llama_experiments gait_sweep --gait trot --out-dir /tmp/sweep_trot --jobs 2
#   turn:     rosrun llama_experiments gait_sweep --gait turn --out-dir /tmp/sweep_turn --jobs 2
#   sidestep: rosrun llama_experiments gait_sweep --gait sidestep --out-dir /tmp/sweep_sidestep --jobs 2
trot_speed_per_hz: 0.340    # [m] trot forward speed / f, DY = 0 rows of the trot sweep
trot_yaw_per_dy: 0.908      # [rad] trot yaw rate / (DY f), DY != 0 rows of the trot sweep
turn_yaw_rate_gain: 2.20    # [-] turn yaw rate / (yaw f), the turn sweep
sidestep_speed_gain: 2.19   # [-] sidestep lateral speed / (lateral f), the sidestep sweep
# Choices, not measurements:
dead_band_speed: 0.02       # [m/s] |vx|, |vy| below it count as 0
dead_band_yaw_rate: 0.05    # [rad/s] |wz| below it counts as 0
yaw_rate_weight: 1.0        # [m/s per rad/s] a yaw rate error of 1 rad/s weighs as a speed error of 1 m/s
