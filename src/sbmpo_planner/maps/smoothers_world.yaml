# A 15 x 15 m map at 0.05 m from ros-navigation/navigation2, tools/smoother_benchmarking/maps/
# (Apache-2.0), unchanged; the benchmark routes on it are in scripts/benchmark_set.py.
image: smoothers_world.pgm
resolution: 0.050000
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
