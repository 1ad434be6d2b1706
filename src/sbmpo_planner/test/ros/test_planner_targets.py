#!/usr/bin/python3
"""planner_targets.py: the table of saved bench_planner runs, its bad input, and one real run."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rostest

PKG = 'sbmpo_planner'
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data')


def run(*args):
    p = subprocess.run(['rosrun', PKG, 'planner_targets.py'] + list(args), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def saved(*names):
    return [os.path.join(DATA, n) for n in names]


class PlannerTargets(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='planner_targets_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_saved_runs_give_each_runs_median_and_the_count_at_or_below_the_target(self):
        rc, out, err = run('--from-json', *saved('bench_plan_run1.json', 'bench_plan_run2.json', 'bench_plan_run3.json'))
        self.assertEqual(rc, 0, err)
        rows = [l for l in out.splitlines() if l.startswith('| ') and 'problem' not in l]
        self.assertEqual(rows, ['| gap / energy | 1.52, 1.61, 1.49 | 1.52 | 3 of 3 |',
                                # 2.10 is at the target: met
                                '| scattered / energy | 2.10, 2.11, 1.98 | 2.10 | 2 of 3 |',
                                '| scattered / distance | 2.31, 1.97, 2.05 | 2.05 | 2 of 3 |'])
        self.assertIn('target 2.10 ms', out)

    def test_another_target(self):
        rc, out, err = run('--target', '2.0', '--from-json', *saved('bench_plan_run1.json', 'bench_plan_run2.json', 'bench_plan_run3.json'))
        self.assertEqual(rc, 0, err)
        self.assertIn('| scattered / energy | 2.10, 2.11, 1.98 | 2.10 | 1 of 3 |', out)
        self.assertIn('| gap / energy | 1.52, 1.61, 1.49 | 1.52 | 3 of 3 |', out)

    def test_bad_input_is_one_line_naming_it(self):
        cases = [(['--from-json'] + saved('bench_plan_old.json'), 'solve_median_ms'),
                 (['--from-json', os.path.join(self.tmp, 'missing.json')], 'missing.json'),
                 (['--runs', '0'], '--runs'),
                 (['--params', os.path.join(self.tmp, 'none.yaml')], 'none.yaml'),
                 (['--set', 'everything'], '--set')]
        not_bench = os.path.join(self.tmp, 'other.json')
        with open(not_bench, 'w') as f:
            json.dump({'benchmarks': [{'name': 'BM_SetMap/gap', 'run_type': 'iteration'}]}, f)
        cases.append((['--from-json', not_bench], 'no BM_Plan median'))
        for args, named in cases:
            rc, out, err = run(*args)
            self.assertNotEqual(rc, 0, args)
            self.assertEqual(len(err.strip().splitlines()), 1, err)
            self.assertIn(named, err)
            self.assertEqual(out, '')

    def test_a_real_run_of_bench_planner(self):
        fast = os.path.join(rospkg.RosPack().get_path(PKG), 'config', 'sbmpo_fast.yaml')
        table = os.path.join(self.tmp, 'targets.md')
        rc, out, err = run('--params', fast, '--filter', 'BM_Plan/gap/energy/', '--runs', '1', '--min-time', '0.01',
                           '--cpu', '-1', '--out', table, '--json-dir', os.path.join(self.tmp, 'json'))
        self.assertEqual(rc, 0, err)
        self.assertIn('sbmpo_fast.yaml, run 1 of 1', err)
        self.assertRegex(out, r'\| gap / energy \| [0-9]+\.[0-9]{2} \| [0-9]+\.[0-9]{2} \| [01] of 1 \|')
        self.assertNotIn('scattered', out)
        with open(table) as f:
            self.assertEqual(f.read(), out)
        with open(os.path.join(self.tmp, 'json', 'sbmpo_fast_1.json')) as f:
            report = json.load(f)
        medians = [b for b in report['benchmarks'] if b.get('aggregate_name') == 'median']
        self.assertEqual([b['run_name'] for b in medians], ['BM_Plan/gap/energy/repeats:10'])
        self.assertEqual(medians[0]['exact'], 1.0)
        value = float(re.search(r'\| gap / energy \| ([0-9.]+) \|', out).group(1))
        self.assertAlmostEqual(value, medians[0]['solve_median_ms'], delta=0.005)

    def test_another_set_of_problems(self):
        fast = os.path.join(rospkg.RosPack().get_path(PKG), 'config', 'sbmpo_fast.yaml')
        rc, out, err = run('--params', fast, '--set', 'held_out', '--filter', 'BM_Plan/wall_21/distance/', '--runs', '1',
                           '--min-time', '0.01', '--cpu', '-1')
        self.assertEqual(rc, 0, err)
        self.assertRegex(out, r'\| wall_21 / distance \| [0-9]+\.[0-9]{2} \| [0-9]+\.[0-9]{2} \| [01] of 1 \|')


if __name__ == '__main__':
    rostest.rosrun(PKG, 'test_planner_targets', PlannerTargets)
