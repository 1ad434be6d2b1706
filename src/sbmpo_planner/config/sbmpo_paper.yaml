# The paper's costs: config/sbmpo.yaml without the cost terms and the turn margin this stack adds
# to the paper's (Eq. 1 energy, or the distance): no start or transition energies, no turn margin,
# no keep-clear penalty (the search itself is the shipped one, refinements included). For
# comparisons with the paper's figures (docs/planner.md "Where the time goes"):
# rosrun sbmpo_planner bench_planner --params=$(rospack find sbmpo_planner)/config/sbmpo_paper.yaml
base: sbmpo.yaml
transition_energy_per_hz: 0  # the paper's steady-stride energy: no transient between strides
start_energy_per_hz: 0       # nor from the stand
turn_margin: 0               # the paper's planner turns over the model's whole DY range
soft_penalty: 0              # no keep-clear zone (its soft_inflation then costs nothing)
