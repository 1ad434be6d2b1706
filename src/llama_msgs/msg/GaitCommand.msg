# High-level trot command for the next stride. The simulator applies it at the
# next stride boundary (Section III-B); values outside the control domain
# (f in [2.5, 4.74] Hz, dy in [-0.12, 0.12]) are clamped with a warning.
std_msgs/Header header   # stamp: when the command was issued (sim time)
float64 f                # stride frequency [Hz]; stride duration = 1/f [s]
float64 dy               # turn gain DY [-]: lateral toe motion per metre of stroke (docs/controller.md), positive turns left (CCW)
