# The closest plans: 0.1 m cells near obstacles, 128 heading cells, 40 samples per expansion, at
# several times the planning time. For planning studies; navigate.launch uses sbmpo.yaml. Its
# figures: docs/planner.md "Current figures".
base: sbmpo.yaml
samples_per_expansion: 40   # more controls per expansion: closer plans
heading_cells: 128          # finer headings
fine_xy_factor: 3           # 0.1 m cells near obstacles, so that states threading a passage are not merged away
turn_margin: 0              # a margin moved plans into the scattered field or found none (docs/history/navigation.md)
soft_inflation: 0           # no keep-clear zone: the plans compared with the reference are the closest ones
soft_penalty: 0             # (either 0 turns the zone off)
