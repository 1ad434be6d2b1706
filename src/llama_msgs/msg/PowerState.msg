# Electrical power of the 12 DC motors (Eq. 3, 4 of the paper). Motor-side
# quantities: joint torque = gear_ratio * motor_torque, joint speed = motor_speed / gear_ratio.
std_msgs/Header header
string[] joint_names          # one entry per motor, same order as the arrays below
float64[] motor_torque        # motor-side torque after the torque-speed limit [N*m]
float64[] motor_speed         # motor-side angular velocity [rad/s]
float64[] power               # electrical power per motor, Eq. 4, regeneration rule applied [W]
float64 total_power           # sum of power [W]
float64 energy                # electrical energy since the simulation started [J]
