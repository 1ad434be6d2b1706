"""Ports for private ROS masters (rviz_export.py here, navigation_run.py in llama_system_tests)."""

import random
import socket


def free_port(rng=None):
    """A free TCP port below the kernel's ephemeral range. A port found with bind(("", 0)) and
    released can be handed to the next socket bound to port 0 (roslaunch's or a node's own
    server) before the master binds it: "Address already in use" (1 run of 120 did).
    rng: the random.Random to draw candidates with (default: one seeded by the system, so that
    concurrent runs draw different ports)."""
    try:
        with open("/proc/sys/net/ipv4/ip_local_port_range") as fh:
            low = int(fh.read().split()[0])
    except (OSError, ValueError, IndexError):
        low = 32768
    for port in (rng or random.Random()).sample(range(max(1024, low - 16384), low), 64):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return port
    raise RuntimeError("no free TCP port below %d" % low)
