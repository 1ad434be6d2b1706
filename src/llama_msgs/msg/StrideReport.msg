# One finished stride (one full gait cycle) as measured in the simulator.
# This is what rosbag records for training the stride model.
std_msgs/Header header             # stamp: end of the stride (sim time); frame_id: odom
uint32 index                       # stride counter since the controller started
bool startup                       # true for strides of the start-up transient (excluded from training)
uint32 strides_since_change        # strides since the gait last changed: 0 for the first stride of a new
                                   # command and for the first after the start-up, 1 for the next, ...
                                   # (the settling strides train leaves out, see stride_model docs)
float64 f                          # commanded frequency during the stride [Hz]
float64 dy                         # commanded turn gain DY during the stride [-] (trot)
uint8 gait                         # commanded gait (llama_msgs/GaitCommand's TROT, TURN, SIDESTEP)
float64 yaw                        # commanded toe sweep rotation [rad] (turn)
float64 lateral                    # commanded lateral toe sweep [m] (sidestep)
float64 duration                   # measured stride duration [s]
geometry_msgs/Pose2D start_pose    # trunk pose at the stride start [m, m, rad]
geometry_msgs/Pose2D end_pose      # trunk pose at the stride end [m, m, rad]
float64 vx                         # mean forward velocity in the body frame of the start pose [m/s]
float64 vy                         # mean lateral velocity in the body frame of the start pose [m/s]
float64 omega                      # mean yaw rate [rad/s]
float64 mean_power                 # mean total electrical power of the 12 motors [W]
float64 energy                     # electrical energy spent during the stride [J]
