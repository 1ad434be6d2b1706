# SBMPO planner parameters (PlannerParams, include/sbmpo_planner/params.h; same defaults).
cost: energy                # energy (Eq. 1) or distance
sampler: halton             # halton, grid, random or turns (DY values at one frequency)
samples_per_expansion: 24   # controls (f, DY) propagated per expansion
turn_frequency: 0           # [Hz] the turns sampler's f; 0: the cheapest per metre (ignored by the others)
seed: 0                     # Halton skip / random seed
xy_resolution: 0.3          # implicit grid cell in x and y [m]
heading_cells: 96           # implicit grid cells over 2 pi of heading
fine_xy_factor: 1           # x/y cells this many times smaller near obstacles (1: off). Off for
                            # navigation: with 3 the scattered plans thread the field and the
                            # tracker's cross-track error (up to 0.5 m) touched a cylinder in 1 of
                            # 4 runs; sbmpo_fine.yaml turns it on (docs/planner.md)
fine_clearance: 0.1         # [m] "near": clearance below the footprint's reach plus this
propagation: paper          # paper (Eq. 6-8) or arc (exact constant-twist integration)
heuristic: obstacle         # obstacle (geodesic, raised by a wavefront around every obstacle), geodesic (around
                            # large walls), euclidean (straight line) or none; every distance is to the goal
                            # region, times the cost-per-metre bound (docs/planner.md)
heuristic_resolution: 0.2   # [m] the obstacle heuristic's wavefront cells
turn_bound_bearing: 0       # [rad] the obstacle heuristic also bounds the turn a state needs before it heads for the
                            # goal, beyond this bearing (0: the whole turn; 4: no turn bound)
wall_min_length: 2.0        # [m] shortest wall the geodesic heuristic goes around
max_walls: 4                # walls the geodesic heuristic uses at most
wall_selection: on_the_way   # on_the_way: the walls the start's shortest path to the goal runs into (first the
                            # straight line, then the path around those); all: every wall (docs/planner.md)
footprint: {length: 0.7, width: 0.4, inflation: 0.1}   # [m]
max_expansions: 200000
time_limit: 1.0             # [s] per solve / replan
allow_approximate: false    # on a limit, return the path to the node nearest the goal
goal_tolerance: 0.5         # [m] goal radius when a request gives none
transition_energy_per_hz: 107.3  # [J/Hz] energy of a change of f between strides, fitted on the data set:
                            # rosrun stride_model fit_transients.py --bag strides.bag (docs/navigation.md)
start_energy_per_hz: 132.0  # [J/Hz] energy of the start from a stand (times the first stride's f), fitted
                            # on the main job's navigation bags: fit_transients.py --bag results/runs/<s>_<c>.bag ...
transition_distance_per_hz: 0  # [m/Hz] a change of f in the distance cost (not in its predicted distance); 0 is the
                            # paper's cost. 0.149 (the transition energy in metres, 111.1 J/Hz / 747 J/m) holds
                            # the distance plan's f, but its gap plan then turns at the limit for 10 strides
                            # and the tracker drifts 0.6-0.8 m off it (docs/navigation.md)
turn_margin: 0.02           # [m] the plan's DY this far inside the model's range; the tracker keeps the whole range
                            # to correct with (a plan that turns at the limit leaves it nothing on the outside of
                            # the turn). 0 is the paper's planner; with the keep-clear zone below, 0.02 halved the
                            # distance plans' cross-track error (docs/navigation.md)
refine_on_exhaustion: 2     # a search that runs out of graph without reaching the goal (merging lost the way
                            # through) is repeated on cells half and a quarter as large (docs/planner.md)
shift_on_exhaustion: true   # before that, the same search on cells shifted by half a cell in x and y (where the start
                            # lies against the cell boundaries decides what merging keeps; docs/planner.md)
soft_inflation: 0.2         # [m] keep-clear zone beyond the footprint's inflation: a stride whose footprint comes
soft_penalty: 0.5           # this close to an obstacle costs soft_penalty times its cost more (energy and distance
                            # stay as predicted); keeps 0.3 m of room where it is cheap, against the tracker's
                            # 0.1-0.3 m cross-track error (docs/navigation.md "Tracking margin near obstacles")
