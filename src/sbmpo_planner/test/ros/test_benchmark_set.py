#!/usr/bin/python3
"""benchmark_set.py: the same problems on every run, each one a valid scenario."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import rospkg
import rostest

PKG = 'sbmpo_planner'


class BenchmarkSet(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='benchmark_set_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def listing(self, directory, which='all'):
        p = subprocess.run(['rosrun', PKG, 'benchmark_set.py', '--out', directory, '--set', which],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout.split()

    def test_the_set_is_the_same_on_every_run_and_every_problem_is_valid(self):
        first, second = self.listing(os.path.join(self.tmp, 'a')), self.listing(os.path.join(self.tmp, 'b'))
        names = [os.path.basename(f) for f in first]
        self.assertEqual(names, [os.path.basename(f) for f in second])
        self.assertEqual(len(names), 17)
        for a, b in zip(first, second):
            with open(a) as fa, open(b) as fb:
                self.assertEqual(fa.read(), fb.read(), a)
        self.assertEqual([os.path.basename(f) for f in self.listing(os.path.join(self.tmp, 'c'), 'bundled')],
                         ['gap.yaml', 'scattered.yaml'])
        # Every problem loads, and its start and goal are free (one expansion: no search to wait for).
        params = os.path.join(self.tmp, 'one.yaml')
        with open(params, 'w') as f:
            f.write('base: %s\nmax_expansions: 1\n' % os.path.join(rospkg.RosPack().get_path(PKG), 'config', 'sbmpo.yaml'))
        for scenario in first:
            p = subprocess.run(['rosrun', PKG, 'sbmpo_plan', '--scenario', scenario, '--cost', 'distance', '--params', params,
                                '--json'], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=60)
            self.assertNotIn('invalid', p.stdout + p.stderr, scenario)
            status = json.loads(p.stdout)['status']
            self.assertIn(status, ('no_path', 'exact'), scenario)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'test_benchmark_set', BenchmarkSet)
