#!/usr/bin/python3
"""Median planning time of a planner config against a target (issue 6: 2.1 ms on one core), measured
so that a shared machine's slow phases move it as little as they can:

- bench_planner's BM_Plan, pinned to one core (--cpu);
- its ten repetitions per problem interleaved at random with the other problems' (Google
  Benchmark's --benchmark_enable_random_interleaving), so that a slow phase of a few seconds
  spreads over all problems instead of falling on one problem's repetitions;
- per repetition the median of its solves, each timed by the planner itself (the counter
  solve_median_ms), and per run the median over the ten repetitions.

  rosrun sbmpo_planner planner_targets.py [--params A.yaml[,B.yaml]] [--runs N] [--cpu K]
                                          [--target MS] [--filter REGEX] [--out FILE.md]
                                          [--set bundled|held_out|all]
  rosrun sbmpo_planner planner_targets.py --from-json RUN.json [RUN.json ...]

A run takes about 30 s on the bundled problems (ten repetitions of at least 0.5 s for each of the
four); --set takes benchmark_set.py's other sets (all: about 2 minutes a run).
Prints a Markdown table (and writes it to --out): per problem, each run's median, the median of the
runs, and how many runs were at or below the target. With --json-dir each run's bench_planner JSON
is kept. Timings are measurements of this machine, not tests: the exit status is 0 whether or not
the target is met, and non-zero only when bench_planner fails.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def share_dir():
    """The package's directory as rospack finds it (also used by planner_quality.py)."""
    out = subprocess.run(['rospack', 'find', 'sbmpo_planner'], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit('%s: rospack cannot find sbmpo_planner (source install/setup.bash)' % os.path.basename(sys.argv[0]))
    return out.stdout.strip()


def bench_binary(share):
    """bench_planner beside the package's share directory (install/sbmpo_planner/share/sbmpo_planner
    -> install/sbmpo_planner/lib/sbmpo_planner), else in a prefix of CMAKE_PREFIX_PATH (a devel
    space, where rospack finds the sources)."""
    prefixes = [os.path.join(share, '..', '..')] + [p for p in os.environ.get('CMAKE_PREFIX_PATH', '').split(':') if p]
    for prefix in prefixes:
        path = os.path.normpath(os.path.join(prefix, 'lib', 'sbmpo_planner', 'bench_planner'))
        if os.access(path, os.X_OK):
            return path
    sys.exit('%s: bench_planner not found beside %s or in CMAKE_PREFIX_PATH (build the workspace first)'
             % (os.path.basename(sys.argv[0]), share))


def medians(report):
    """{problem: median over the repetitions of solve_median_ms [ms]} of one bench_planner JSON
    report (its BM_Plan aggregates); problem is 'scenario/cost'."""
    out = {}
    for b in report.get('benchmarks', []):
        if b.get('run_type') != 'aggregate' or b.get('aggregate_name') != 'median':
            continue
        parts = b.get('run_name', '').split('/')
        if len(parts) < 3 or parts[0] != 'BM_Plan':
            continue
        if 'solve_median_ms' not in b:
            raise ValueError('%s has no solve_median_ms counter (a bench_planner older than 52e5420?)' % b['run_name'])
        out[parts[1] + '/' + parts[2]] = float(b['solve_median_ms'])
    if not out:
        raise ValueError('no BM_Plan median in the report')
    return out


def table(label, runs, target):
    """Markdown lines for one config: runs is a list of medians() dicts."""
    problems = sorted({p for r in runs for p in r}, key=lambda p: (p.split('/')[0], p.split('/')[1] != 'energy'))
    lines = ['%s, target %.2f ms (median of each run in ms; the runs in order)' % (label, target), '',
             '| problem | runs | median of the runs | runs at or below the target |', '|---|---|---|---|']
    for p in problems:
        values = [r[p] for r in runs if p in r]
        met = sum(1 for v in values if v <= target)
        lines.append('| %s | %s | %.2f | %d of %d |' % (p.replace('/', ' / '), ', '.join('%.2f' % v for v in values),
                                                       statistics.median(values), met, len(values)))
    return lines


def run_bench(bench, params, cpu, filt, min_time, scenarios=None):
    cmd = [bench, '--params=' + params, '--benchmark_filter=' + filt,
           '--benchmark_enable_random_interleaving=true', '--benchmark_format=json']
    if scenarios:
        cmd.append('--scenarios=' + ','.join(scenarios))
    if min_time:
        cmd.append('--benchmark_min_time=%g' % min_time)
    pin = None
    if cpu is not None:
        def pin():
            os.sched_setaffinity(0, {cpu})
    out = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=pin)
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or ['no message'])[-1]
        sys.exit('planner_targets.py: bench_planner failed (%d): %s' % (out.returncode, last))
    return json.loads(out.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--params', help='comma-separated planner configs (default: config/sbmpo_fast.yaml)')
    ap.add_argument('--runs', type=int, default=3, help='bench_planner runs per config (default 3)')
    ap.add_argument('--cpu', type=int, help='the core to pin to (default: the last one; -1: no pinning)')
    ap.add_argument('--target', type=float, default=2.1, help='[ms] (default 2.1, the paper\'s gap / energy time)')
    ap.add_argument('--filter', default='BM_Plan/', help='bench_planner --benchmark_filter (default BM_Plan/)')
    ap.add_argument('--min-time', type=float, default=0.0, help='[s] per repetition (default: bench_planner\'s)')
    ap.add_argument('--json-dir', help='keep each run\'s bench_planner JSON here')
    ap.add_argument('--out', help='also write the table to this Markdown file')
    ap.add_argument('--from-json', nargs='+', metavar='RUN.json', help='summarise saved runs instead of running')
    ap.add_argument('--set', default='bundled', help='benchmark_set.py\'s problems: bundled (default), held_out or all')
    a = ap.parse_args()
    if a.runs < 1:
        sys.exit('planner_targets.py: --runs must be at least 1, not %d' % a.runs)
    lines = []
    if a.from_json:
        runs = []
        for path in a.from_json:
            try:
                with open(path) as f:
                    runs.append(medians(json.load(f)))
            except (OSError, ValueError) as e:
                sys.exit('planner_targets.py: %s: %s' % (path, e))
        lines += table(', '.join(os.path.basename(p) for p in a.from_json), runs, a.target)
    else:
        share = share_dir()
        bench = bench_binary(share)
        import benchmark_set  # (the script beside this one)
        if a.set not in benchmark_set.SETS:
            sys.exit('planner_targets.py: --set must be one of %s, not %s' % (', '.join(benchmark_set.SETS), a.set))
        scenarios = None
        if a.set != 'bundled':
            scenarios = benchmark_set.problems(a.set, tempfile.mkdtemp(prefix='planner_targets_'), share)
        configs = a.params.split(',') if a.params else [os.path.join(share, 'config', 'sbmpo_fast.yaml')]
        for c in configs:
            if not os.path.isfile(c):
                sys.exit('planner_targets.py: no such planner config: %s' % c)
        cores = sorted(os.sched_getaffinity(0))
        cpu = cores[-1] if a.cpu is None else (None if a.cpu < 0 else a.cpu)
        if cpu is not None and cpu not in cores:
            sys.exit('planner_targets.py: --cpu %d is not one of this process\'s cores %s' % (cpu, cores))
        if a.json_dir:
            os.makedirs(a.json_dir, exist_ok=True)
        for c in configs:
            runs = []
            for i in range(a.runs):
                print('planner_targets.py: %s, run %d of %d' % (os.path.basename(c), i + 1, a.runs), file=sys.stderr)
                report = run_bench(bench, c, cpu, a.filter, a.min_time, scenarios)
                if a.json_dir:
                    with open(os.path.join(a.json_dir, '%s_%d.json' % (os.path.splitext(os.path.basename(c))[0], i + 1)), 'w') as f:
                        json.dump(report, f)
                try:
                    runs.append(medians(report))
                except ValueError as e:
                    sys.exit('planner_targets.py: %s: %s' % (c, e))
            if lines:
                lines.append('')
            lines += table('%s, %s' % (os.path.basename(c), 'core %d' % cpu if cpu is not None else 'not pinned'),
                           runs, a.target)
    text = '\n'.join(lines) + '\n'
    sys.stdout.write(text)
    if a.out:
        with open(a.out, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
