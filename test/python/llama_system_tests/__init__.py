"""The main job's result tools: navigation results and tables (nav_results, ROS-free) and the
rviz figure bag (figures)."""
