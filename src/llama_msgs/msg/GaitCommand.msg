# High-level command for the next stride. The simulator applies it at the next stride boundary
# (Section III-B); values outside the gait's control domain are clamped with a warning
# (docs/controller.md "Gaits"): f in [2.5, 4.74] Hz for every gait; trot dy in [-0.12, 0.12],
# turn yaw in [-0.30, 0.30] rad, sidestep lateral in [-0.08, 0.08] m. Only the parameter of the
# gait is used; the others should be 0 (a non-zero one is cleared with a warning).
uint8 TROT=0             # the paper's trot: (f, dy)
uint8 TURN=1             # turn in place: (f, yaw)
uint8 SIDESTEP=2         # step sideways: (f, lateral)
std_msgs/Header header   # stamp: when the command was issued (sim time)
float64 f                # stride frequency [Hz]; stride duration = 1/f [s]
float64 dy               # trot: turn gain DY [-], lateral toe motion per metre of stroke (docs/controller.md), positive turns left (CCW)
uint8 gait               # TROT, TURN or SIDESTEP (0, the default, is the paper's trot)
float64 yaw              # turn: rotation each planted toe sweeps about the trunk centre [rad], positive turns left (CCW)
float64 lateral          # sidestep: lateral sweep of every planted toe [m], positive moves the trunk left
