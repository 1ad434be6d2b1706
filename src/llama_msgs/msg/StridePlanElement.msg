# One planned stride: the control and the pose the model predicts at its end.
float64 f                   # stride frequency [Hz]
float64 dy                  # turn gain DY [-]
float64 duration            # stride duration 1/f [s]
geometry_msgs/Pose2D pose   # predicted trunk pose at the end of the stride (map frame) [m, m, rad]
float64 energy              # predicted electrical energy of the stride [J]
float64 distance            # predicted distance travelled during the stride [m]
