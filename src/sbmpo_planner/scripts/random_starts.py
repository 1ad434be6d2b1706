#!/usr/bin/python3
"""Plans from seeded random start poses (free position, any heading) of a scenario with several
planner configs, and compares them: how many find a plan, their cost against the cheapest of the
configs' plans for the same start, and their expansions.

  rosrun sbmpo_planner random_starts.py --scenario S.yaml --params A.yaml,B.yaml [--starts N]
                                        [--seed K] [--cost energy|distance]

Each plan is one `sbmpo_plan` run; starts whose pose is refused (in an obstacle) are drawn again.
Prints a Markdown table per cost. Timings are not compared (each run plans once, cold).
"""
import argparse
import json
import math
import os
import random
import re
import subprocess
import sys
import tempfile


def plan(scenario, cost, params):
    out = subprocess.run(['rosrun', 'sbmpo_planner', 'sbmpo_plan', '--scenario', scenario, '--cost', cost, '--params',
                          params, '--json'], capture_output=True, text=True)
    try:
        d = json.loads(out.stdout)
    except ValueError:
        sys.exit('random_starts.py: sbmpo_plan failed: %s' % (out.stderr.strip().splitlines() or ['no output'])[-1])
    p = d.get('predicted', {})
    return d['status'], p.get('energy_J' if cost == 'energy' else 'distance_m', 0.0), d['expansions']


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--scenario', required=True)
    ap.add_argument('--params', required=True, help='comma-separated planner configs')
    ap.add_argument('--starts', type=int, default=20)
    ap.add_argument('--seed', type=int, default=7)
    ap.add_argument('--cost', choices=('energy', 'distance'), action='append', help='(default both)')
    a = ap.parse_args()
    configs = a.params.split(',')
    for c in configs + [a.scenario]:
        if not os.path.isfile(c):
            sys.exit('random_starts.py: no such file: %s' % c)
    with open(a.scenario) as f:
        text = f.read()
    b = re.search(r'bounds: \{x_min: ([-\d.]+), x_max: ([-\d.]+), y_min: ([-\d.]+), y_max: ([-\d.]+)\}', text)
    if not b or not re.search(r'start: \{[^}]*\}', text):
        sys.exit('random_starts.py: %s: needs one-line bounds and start maps' % a.scenario)
    x0, x1, y0, y1 = map(float, b.groups())
    costs = a.cost or ['energy', 'distance']
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix='random_starts_')
    # The copy lives elsewhere: a relative map path is made absolute.
    here = os.path.dirname(os.path.abspath(a.scenario))
    text = re.sub(r'^map: *([^/\s][^\s]*)', lambda m: 'map: ' + os.path.join(here, m.group(1)), text, flags=re.M)
    rows = []
    while len(rows) < a.starts:
        pose = (rng.uniform(x0 + 1, x1 - 1), rng.uniform(y0 + 1, y1 - 1), rng.uniform(-math.pi, math.pi))
        path = os.path.join(work, 'start.yaml')
        with open(path, 'w') as f:
            f.write(re.sub(r'start: \{[^}]*\}', 'start: {x: %.3f, y: %.3f, yaw: %.3f}' % pose, text))
        row = {c: [plan(path, c, p) for p in configs] for c in costs}
        if any(r[0] in ('invalid_start', 'invalid_goal') for rs in row.values() for r in rs):
            continue
        rows.append(row)
        print('random_starts.py: start %d of %d at %.2f, %.2f, %.2f' % ((len(rows), a.starts) + pose), file=sys.stderr)
    for c in costs:
        print('%s, %d starts (seed %d) on %s\n' % (c, len(rows), a.seed, os.path.basename(a.scenario)))
        print('| config | found | mean cost over the cheapest | worst | median expansions |\n|---|---|---|---|---|')
        for i, name in enumerate(configs):
            excess, expansions = [], []
            for row in rows:
                found = [r[1] for r in row[c] if r[0] == 'exact']
                expansions.append(row[c][i][2])
                if row[c][i][0] == 'exact':
                    excess.append(100.0 * (row[c][i][1] / min(found) - 1.0))
            expansions.sort()
            print('| %s | %d of %d | %+.1f %% | %+.1f %% | %d |' % (
                os.path.basename(name), len(excess), len(rows), sum(excess) / max(1, len(excess)),
                max(excess) if excess else 0.0, expansions[len(expansions) // 2]))
        print()


if __name__ == '__main__':
    main()
