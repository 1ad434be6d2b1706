#!/usr/bin/env python3
"""Step-size stability of the ground contact integration (docs/simulator.md).

One contact point of effective mass m on the spring K and damper B, stepped at
dt like the simulator does (symplectic Euler: velocity first, then position).
Prints the spectral radius of the one-step map (stable when < 1) for
  explicit: F = K d_n + B dd_n          (spring and damper at the start of the step)
  ours:     F = K d_n + B dd_{n+1}      (damper at the predicted end-of-step velocity)
Usage: contact_stability.py [dt]   (default 5e-4 s)
"""
import sys

import numpy as np

K = 1.0e6


def radius(m, b, dt, implicit_damper):
    a = K * dt * dt / m  # spring number
    c = b * dt / m       # damper number
    # State (penetration d, r = dt * penetration rate); the upward force F slows
    # the penetration: r' = r - dt^2 F / m, then d' = d + r'.
    if implicit_damper:
        f = lambda d, r: (a * d + c * r) / (1.0 + c)  # dt^2 F / m with the damper on r'
    else:
        f = lambda d, r: a * d + c * r
    step = np.zeros((2, 2))
    for j, (d, r) in enumerate(((1.0, 0.0), (0.0, 1.0))):
        r_new = r - f(d, r)          # the force pushes the penetration back
        step[:, j] = (d + r_new, r_new)
    return max(abs(np.linalg.eigvals(step)))


def main():
    dt = float(sys.argv[1]) if len(sys.argv) > 1 else 5e-4
    print(f"dt = {dt:g} s, K = {K:g} N/m; spectral radius (stable < 1)")
    print(f"{'m_eff [kg]':>10} {'B [N s/m]':>10} {'K dt^2/m':>9} {'B dt/m':>7} {'explicit':>9} {'ours':>7}")
    for m in (0.05, 0.1, 0.25, 0.5, 1.0, 16.0):
        for b in (0.0, 1.0e3):
            print(f"{m:>10g} {b:>10g} {K * dt * dt / m:>9.3f} {b * dt / m:>7.3f} "
                  f"{radius(m, b, dt, False):>9.3f} {radius(m, b, dt, True):>7.3f}")


if __name__ == "__main__":
    main()
