# The fast planner: sbmpo.yaml with the turns sampler (7 DY values at the frequency whose straight
# stride costs least per metre, 4.74 Hz with the default model), 0.35 m cells and 128 heading cells;
# the shipped config's costs and everything else. On the bundled problems its plans are 0.9-1.7 %
# above the best 10x/4x references (the shipped config's 1.2-8.0 %) in 1.7-2.4 ms (2.1-5.0 ms) on
# the VM of 2026-12-18, 1.9-2.8 ms (2.4-5.6 ms) on the slower one of 2026-12-21, and 1.6-2.3 ms
# (2.3-5.4 ms) there on 2026-12-22 (docs/planner.md "A turn-rate sampler", "Lazy collision
# checks", "The geodesic heuristic's queries" and "Walls on the way", also for held-out problems
# and closed-loop runs). For planning studies; navigate.launch uses sbmpo.yaml (this one plans
# every stride at one frequency, which shrinks the energy-against-distance comparison of the main job).
base: sbmpo.yaml
sampler: turns              # DY values at one frequency (turn_frequency; 0: the cheapest per metre)
samples_per_expansion: 7    # 7 DY values cover the turn range
xy_resolution: 0.35         # coarser cells: fewer states to expand
heading_cells: 128          # finer headings, so that merging keeps the turns' small heading changes apart
