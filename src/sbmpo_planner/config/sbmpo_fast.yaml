# The fast planner: sbmpo.yaml with the turns sampler at the cheapest frequency, coarser cells and
# finer headings. For planning studies; navigate.launch uses sbmpo.yaml (this one plans every stride
# at one frequency). Its figures: docs/planner.md "Current figures".
base: sbmpo.yaml
sampler: turns              # DY values at one frequency (turn_frequency; 0: the cheapest per metre)
samples_per_expansion: 7    # 7 DY values cover the turn range
xy_resolution: 0.35         # coarser cells: fewer states to expand
heading_cells: 128          # finer headings, so that merging keeps the turns' small heading changes apart
