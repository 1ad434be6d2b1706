# The paper's costs: sbmpo.yaml without the cost terms and the turn margin this stack adds (the
# search itself is the shipped one). For comparisons with the paper (docs/planner.md):
# rosrun sbmpo_planner bench_planner --params=$(rospack find sbmpo_planner)/config/sbmpo_paper.yaml
base: sbmpo.yaml
transition_energy_per_hz: 0  # the paper's steady-stride energy: no transient between strides
start_energy_per_hz: 0       # nor from the stand
turn_margin: 0               # the paper's planner turns over the model's whole DY range
soft_penalty: 0              # no keep-clear zone (its soft_inflation then costs nothing)
