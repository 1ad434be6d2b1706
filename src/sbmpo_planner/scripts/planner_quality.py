#!/usr/bin/python3
"""Plan quality and planning time of two planner configs on a set of benchmark_set.py's problems
(default held_out: the bundled scenarios and six held-out ones, seeded cylinder fields and walls with
a gap; all: the whole benchmark set), against the best of the two configs' 10x-samples /
4x-finer-grid references (bench_planner's BM_Reference).

  rosrun sbmpo_planner planner_quality.py [--out DIR] [--params A.yaml,B.yaml] [--set held_out|all]

Writes DIR/quality.md (the table) and DIR/quality.json, and DIR/scenarios/*.yaml. About 9 minutes
on one core for the held-out set (the references of the shipped config take most of it).
"""
import argparse
import json
import os
import subprocess
import sys

import benchmark_set  # (the scripts beside this one)
from planner_targets import bench_binary, share_dir


def amount(value, cost):
    """A plan cost as the table prints it: joules for energy, metres for distance."""
    return '{:,.0f} J'.format(value) if cost == 'energy' else '%.3f m' % value


def run_bench(bench, params, scenarios):
    cmd = [bench, '--params=' + params, '--scenarios=' + ','.join(scenarios),
           '--benchmark_filter=BM_Plan|BM_Reference', '--benchmark_format=json']
    print('planner_quality.py: %s' % ' '.join(cmd), file=sys.stderr, flush=True)
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit('planner_quality.py: bench_planner failed: %s' % out.stderr.strip().splitlines()[-1:])
    rows = {}
    for b in json.loads(out.stdout)['benchmarks']:
        name = b['run_name'].split('/repeats')[0]
        kind, problem, cost = name.split('/')[:3]
        row = rows.setdefault((problem, cost), {})
        if kind == 'BM_Plan' and b.get('aggregate_name') == 'median':
            row['ms'] = b['cpu_time']
            row['expansions'] = b['expansions']
        elif kind == 'BM_Reference' and b.get('run_type') == 'iteration':
            row['cost'] = b['default_cost']
            row['reference'] = b['reference_cost']
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--out', default='results/planner_quality', help='output directory')
    ap.add_argument('--params', default='', help='two comma-separated parameter files (default: the shipped '
                    'config/sbmpo.yaml and config/sbmpo_fast.yaml)')
    ap.add_argument('--set', default='held_out', choices=benchmark_set.SETS, help='the problems (default held_out)')
    args = ap.parse_args()
    share = share_dir()
    configs = args.params.split(',') if args.params else [share + '/config/sbmpo.yaml', share + '/config/sbmpo_fast.yaml']
    if len(configs) != 2 or not all(os.path.isfile(c) for c in configs):
        sys.exit('planner_quality.py: --params needs two existing parameter files, got %s' % args.params)
    os.makedirs(os.path.join(args.out, 'scenarios'), exist_ok=True)
    scenarios = benchmark_set.problems(args.set, os.path.join(args.out, 'scenarios'), share)
    bench = bench_binary(share)
    results = [run_bench(bench, c, scenarios) for c in configs]
    names = [os.path.basename(c) for c in configs]
    lines = ['| problem | cost | best reference | %s | %s |' % tuple(names), '|---|---|---|---|---|']
    summary = [[] for _ in configs]
    table = []
    for key in sorted(results[0], key=lambda k: (k[0] not in ('gap', 'scattered'), k)):
        refs = [r[key].get('reference', 0.0) for r in results]
        refs = [x for x in refs if x > 0.0]
        if not refs:
            continue
        best = min(refs)
        cells = []
        for i, r in enumerate(results):
            row = r[key]
            excess = 100.0 * (row['cost'] / best - 1.0) if row.get('cost', 0.0) > 0.0 else float('inf')
            summary[i].append(excess)
            cells.append('%s, %+.1f %%, %.2f ms' % (amount(row.get('cost', 0.0), key[1]), excess, row.get('ms', float('nan'))))
        table.append({'problem': key[0], 'cost': key[1], 'best_reference': best,
                      'configs': [dict(r[key], config=n) for r, n in zip(results, names)]})
        lines.append('| %s | %s | %s | %s | %s |' % (key[0], key[1], amount(best, key[1]), cells[0], cells[1]))
    for i, n in enumerate(names):
        s = summary[i]
        lines.append('')
        lines.append('%s: %d of %d plans within 3 %% of the best reference, mean %+.1f %%, worst %+.1f %%'
                     % (n, sum(1 for x in s if x <= 3.0), len(s), sum(s) / len(s), max(s)))
    text = '\n'.join(lines) + '\n'
    with open(os.path.join(args.out, 'quality.md'), 'w') as f:
        f.write(text)
    with open(os.path.join(args.out, 'quality.json'), 'w') as f:
        json.dump(table, f, indent=1)
    print(text)


if __name__ == '__main__':
    main()
