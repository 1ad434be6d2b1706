# SBMPC tracker parameters (TrackerParams, include/sbmpo_planner/sbmpc_tracker.h; same defaults).
position_tolerance: 0.05   # [m] cross-track error up to which the plan's control is sent unchanged
heading_tolerance: 0.05    # [rad] heading error up to which the plan's control is sent unchanged
heading_weight: 0.25       # [m/rad] heading error in the tracking cost
along_track_weight: 0.3    # along-track error weight relative to cross-track (stride length is nearly fixed)
horizon: 2                 # strides the receding-horizon SBMPO looks ahead
samples: 32                # controls sampled for the first stride (the planner's sampler kind)
deep_samples: 12           # controls per later stride
refine_samples: 16         # second round around the best first control (0: none)
cost_weight: 0.002         # [m^2 per nominal stride cost] planner cost (energy/distance) in the tracking cost
turn_change_weight: 0.01   # [m^2] cost of a full-range DY change between consecutive strides
frequency_change_weight: 0 # [m^2 per Hz] cost of a change of f between strides whatever the plan's cost; 0 keeps
                           # the paper's tracking (the plan's cost function prices changes). 0.01 makes the
                           # distance runs 13 % cheaper (they change f less), docs/navigation.md
rejoin_distance: 0.75      # [m] farther off the plan: plan again from the robot's pose
rejoin_heading: 1.2        # [rad] heading error beyond which the robot plans again
lookahead_strides: 4       # plan strides ahead of the last position searched for the robot
stall_strides: 4           # give up after this many strides in a row that each moved less than
stall_distance: 0.05       # [m] (pushing against an obstacle)
stand_margin: 0.15         # [m] stand when the predicted pose is this far inside the goal region (a plan
                           # ends at its edge; the odometry ends the goal when the trunk enters)
goal_margin: 0.2           # [m] plans end this far inside the goal region (at least half its radius left): one
                           # that grazed the edge let a robot running 0.1-0.2 m beside it pass the region by
repair: true               # keep an LPA* search so map changes are repaired with replan()
