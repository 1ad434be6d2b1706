# SBMPO planner parameters for the closest plans: 0.1 m cells near obstacles (clearance-adaptive
# merging), 128 heading cells, 40 samples per expansion. Within 1.3 % of the 10x/4x reference on
# the bundled problems at 3-18x the planning time (docs/planner.md "Results"). For planning
# studies; navigate.launch uses sbmpo.yaml.
base: sbmpo.yaml
samples_per_expansion: 40   # more controls per expansion: closer plans
heading_cells: 128          # finer headings
fine_xy_factor: 3           # 0.1 m cells near obstacles, so that states threading a passage are not merged away
turn_margin: 0              # 0.01-0.03 moved plans into the scattered field or found none (merging; docs/navigation.md)
soft_inflation: 0           # no keep-clear zone: the plans compared with the reference are the closest ones
soft_penalty: 0             # (either 0 turns the zone off)
