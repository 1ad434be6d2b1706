# A plan in the control space: one (f, dy) per stride, with predictions.
std_msgs/Header header                 # frame_id: map
string cost                            # "energy" or "distance"
string status                          # exact, approximate, timeout, no_path, invalid_start, invalid_goal
string message                         # human-readable outcome
float64 planning_time_ms               # wall time of the search [ms]
uint32 expansions                      # nodes expanded by the search
geometry_msgs/Pose2D start             # start pose [m, m, rad]
float64 predicted_distance             # sum of stride lengths [m]
float64 predicted_energy               # sum of stride energies [J]
float64 predicted_duration             # sum of stride durations [s]
llama_msgs/StridePlanElement[] strides
