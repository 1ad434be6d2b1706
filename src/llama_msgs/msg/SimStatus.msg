# Health and running totals of the simulation, published by the sim node.
std_msgs/Header header          # stamp: sim time
uint32 collisions               # robot-obstacle collisions since the start
bool fallen                     # latched once the robot has fallen
string fall_reason              # empty while upright
float64 fall_time               # sim time of the fall [s], 0 while upright
float64 energy                  # electrical energy since the start [J]
float64 distance                # ground distance travelled by base_link since the start [m]
uint32 strides                  # finished strides since the start
