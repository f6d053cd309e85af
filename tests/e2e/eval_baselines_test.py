"""End to end: synthesize A2 and WO data, import it, evaluate every bundled baseline ID (A2) and
OoD (WO) with `trajbench eval`, and check the fault policies of the command.

Run by ctest (tests/e2e/CMakeLists.txt) with --trajbench BIN --lib-dir DIR --work DIR.
The checks are properties the issue states, not figures copied from a previous run: every baseline
scores every scene, a map-aware model beats constant velocity on minFDE6 in both domains, the fault
policies give the exit status and counts they promise, and nothing hangs.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ElementTree

ARGS = None
SCENES = 16
HORIZON = 41


def run(*command, expect=None, timeout=600):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=timeout, check=False)
    if expect is not None and result.returncode != expect:
        raise AssertionError(f"{' '.join(map(str, command))} exited {result.returncode}, "
                             f"expected {expect}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    return result


def plugin(name):
    return os.path.join(ARGS.lib_dir, f"libtrajbench_{name}.so")


def cache(domain, task):
    return os.path.join(ARGS.work, f"{domain}_val_{task}.cache")


def setUpModule():
    shutil.rmtree(ARGS.work, ignore_errors=True)
    os.makedirs(ARGS.work)
    for domain in ("a2", "wo"):
        raw = os.path.join(ARGS.work, "raw", domain)
        run(ARGS.trajbench, "synth", "--domain", domain, "--scenes", SCENES, "--seed", 7,
            "--out", raw, expect=0)
        for task in ("marginal", "joint", "sim-agents"):
            run(ARGS.trajbench, "import", "--dataset", domain, "--raw", raw, "--task", task,
                "--horizon", HORIZON, "--threads", 2, "--out", cache(domain, task), expect=0)


def evaluate(name, task, *extra, expect=0, config=None):
    command = [ARGS.trajbench, "eval", "--plugin", plugin(name), "--data", cache("a2", task),
               "--data", cache("wo", task), "--threads", 2, "--format", "json", *extra]
    if config is not None:
        command += ["--plugin-config", json.dumps(config)]
    result = run(*command, expect=expect)
    return json.loads(result.stdout) if expect in (0, 1) else result


class Baselines(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.marginal = {name: evaluate(name, "marginal")
                        for name in ("constant_velocity", "poly_kalman", "lane_follow")}
        cls.joint = {name: evaluate(name, "joint")
                     for name in ("constant_velocity", "poly_kalman", "lane_follow")}
        cls.sim = {name: evaluate(name, "sim-agents", "--subset", "all")
                   for name in ("constant_velocity", "sim_sampler")}

    def check_document(self, document, name, task):
        self.assertEqual(document["plugin"]["name"], name)
        self.assertEqual(document["task"], task)
        self.assertEqual(document["horizon_steps"], HORIZON)
        for side, source in (("id", "a2"), ("ood", "wo")):
            result = document[side]
            self.assertEqual(result["data"]["source"], source)
            self.assertEqual(result["failed_scenes"], 0, result.get("failures"))
            self.assertEqual(result["scenes"], result["data"]["num_scenes"])
            self.assertGreater(result["scenes"], 0)
            for key, value in result["metrics"].items():
                self.assertTrue(math.isfinite(value), f"{side} {key} = {value}")
            for key, (low, high) in result["ci95"].items():
                self.assertLessEqual(low, result["metrics"][key] + 1e-9, key)
                self.assertGreaterEqual(high, result["metrics"][key] - 1e-9, key)
            self.assertGreaterEqual(result["timing"]["predict_ms_p95"],
                                    result["timing"]["predict_ms_p50"])
        for key, delta in document["delta"].items():
            self.assertAlmostEqual(delta["absolute"], delta["ood"] - delta["id"], places=9, msg=key)

    def test_marginal_documents(self):
        for name, document in self.marginal.items():
            self.check_document(document, name, "marginal")
            for side in ("id", "ood"):
                metrics = document[side]["metrics"]
                for key in ("minADE1", "minFDE1", "minADE6", "minFDE6", "MR6"):
                    self.assertIn(key, metrics, f"{name} {side}")
                self.assertLessEqual(metrics["minFDE6"], metrics["minFDE1"] + 1e-9, name)

    def test_lane_follow_beats_constant_velocity_on_min_fde6(self):
        for side in ("id", "ood"):
            lane = self.marginal["lane_follow"][side]["metrics"]["minFDE6"]
            constant = self.marginal["constant_velocity"][side]["metrics"]["minFDE6"]
            self.assertLess(lane, constant, side)

    def test_poly_kalman_modes_help_min_fde6(self):
        for side in ("id", "ood"):
            metrics = self.marginal["poly_kalman"][side]["metrics"]
            self.assertLess(metrics["minFDE6"], metrics["minFDE1"], side)

    def test_joint_documents(self):
        for name, document in self.joint.items():
            self.check_document(document, name, "joint")
            self.assertIn("minSADE6", document["id"]["metrics"], name)

    def test_sim_agents_documents(self):
        for name, document in self.sim.items():
            self.check_document(document, name, "sim-agents")
            self.assertIn("metametric", document["id"]["metrics"], name)

    def test_sim_sampler_beats_constant_velocity_on_realism(self):
        for side in ("id", "ood"):
            sampler = self.sim["sim_sampler"][side]["metrics"]["metametric"]
            constant = self.sim["constant_velocity"][side]["metrics"]["metametric"]
            self.assertGreater(sampler, constant, side)


class Faults(unittest.TestCase):
    def single(self, config, *extra, expect, threads=2, output="json"):
        # Filling the address space takes a while on a loaded machine: the oom mode gets a long
        # deadline so that it is the memory limit, not the clock, that stops it.
        deadline_ms = 20000 if config.get("mode") == "oom" else 500
        command = [ARGS.trajbench, "eval", "--plugin", plugin("fault"), "--plugin-config",
                   json.dumps(config), "--data", cache("a2", "marginal"), "--threads", threads,
                   "--format", output, "--deadline-ms", deadline_ms, "--memory-limit-mb", 256,
                   *extra]
        return run(*command, expect=expect, timeout=120)

    # What each fault mode's failure report must say.
    REASONS = {"crash": "SIGSEGV", "abort": "SIGABRT", "hang": "500 ms", "oom": "memory",
               "nan": "nan", "wrong_shape": "agents", "bad_probs": "sum",
               "throw": "thrown on purpose"}
    # Modes that end the worker's life: the restarted worker counts its calls from 0 again. (In
    # the oom mode the allocation fails under the address-space limit and the C++ helper turns
    # std::bad_alloc into TRAJBENCH_OUT_OF_MEMORY: the worker lives on.)
    KILLING = {"crash", "abort", "hang"}

    def test_every_fault_fails_the_evaluation_under_policy_fail(self):
        for mode, reason in self.REASONS.items():
            result = self.single({"mode": mode, "at_scene": 1}, "--on-failure", "fail", expect=3)
            self.assertIn(reason, result.stderr.lower() if mode in ("nan", "bad_probs")
                          else result.stderr, mode)
            self.assertIn("scene '", result.stderr, mode)

    def test_every_fault_is_counted_under_policy_count(self):
        # One worker, scenes in order; the plugin misbehaves from its second call on. A fault
        # that kills the worker fails every second scene (the restarted worker serves the next
        # one); a bad answer leaves the worker alive, so every scene after the first fails.
        for mode, reason in self.REASONS.items():
            result = self.single({"mode": mode, "at_scene": 1}, "--on-failure", "count",
                                 "--max-restarts", 100, threads=1, expect=0)
            document = json.loads(result.stdout)
            total = document["data"]["num_scenes"]
            expected = total // 2 if mode in self.KILLING else total - 1
            self.assertEqual(document["failure_policy"], "count", mode)
            self.assertEqual(document["failed_scenes"], expected, mode)
            self.assertEqual(len(document["failures"]), expected, mode)
            for failure in document["failures"]:
                text = failure["reason"].lower() if mode in ("nan", "bad_probs") else \
                    failure["reason"]
                self.assertIn(reason, text, mode)

    def test_slow_within_the_deadline_succeeds(self):
        result = self.single({"mode": "slow", "at_scene": 0, "sleep_ms": 20}, expect=0)
        document = json.loads(result.stdout)
        self.assertEqual(document["failed_scenes"], 0)
        self.assertEqual(document["scenes"], document["data"]["num_scenes"])

    def test_restarts_are_bounded(self):
        # Every call crashes; after --max-restarts the plugin counts as unavailable and the
        # evaluation stops even under policy count.
        result = self.single({"mode": "crash", "at_scene": 0}, "--on-failure", "count",
                             "--max-restarts", 2, threads=1, expect=3)
        self.assertIn("restart", result.stderr)

    def test_fail_if_and_junit(self):
        result = self.single({"mode": "none"}, "--fail-if", "minFDE6>0", output="junit",
                             expect=1)
        suite = ElementTree.fromstring(result.stdout)
        failures = suite.findall(".//failure")
        self.assertGreaterEqual(len(failures), 1)
        result = self.single({"mode": "none"}, "--fail-if", "minFDE6<0", expect=0)
        self.assertIn("minFDE6", json.loads(result.stdout)["metrics"])


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--trajbench", required=True)
    parser.add_argument("--lib-dir", required=True)
    parser.add_argument("--work", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0], "-v", *rest])


if __name__ == "__main__":
    main()
