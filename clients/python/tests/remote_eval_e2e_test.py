"""End to end: remote evaluation from the Python example client and from `trajbench remote-eval`
gives the metrics of a local `trajbench eval` of the same model (constant velocity) on the same
caches.

Run by ctest (clients/python/CMakeLists.txt) with /usr/bin/python3, PYTHONPATH the build's python
directory, and --trajbench BIN --plugin LIB --example SCRIPT --work DIR. The reference numbers
are the local evaluation's, computed in this test: the server, the wire and the two clients must
not change a metric (to 1e-9).
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time
import unittest

ARGS = None
SCENES = 12
HORIZON = 41
SUITE = "a2-to-wo-marginal"
METRICS = ["minADE6", "minFDE6", "MR6", "minADE1", "minFDE1"]


def run(*command, expect=0, timeout=600, env=None):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=timeout, check=False, env=env)
    if expect is not None and result.returncode != expect:
        raise AssertionError(f"{' '.join(map(str, command))} exited {result.returncode}, "
                             f"expected {expect}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    return result


def submission_metrics(submission):
    """{split: {metric: value}} of a Submission as protobuf's JSON mapping writes it."""
    metrics = {}
    for split in submission.get("results", []):
        metrics[split["split"]] = {m["name"]: m.get("value", 0.0) for m in split.get("metrics", [])}
    return metrics


def submission_json_metrics(document):
    """{split: {metric: value}} of `trajbench remote-eval --format json` (SubmissionToJson)."""
    return {split: dict(body["metrics"]) for split, body in document["results"].items()}


class RemoteEvalTest(unittest.TestCase):
    server = None
    address = None
    token = None
    local = None

    @classmethod
    def setUpClass(cls):
        work = ARGS.work
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        for domain in ("a2", "wo"):
            raw = os.path.join(work, "raw", domain)
            run(ARGS.trajbench, "synth", "--domain", domain, "--scenes", SCENES, "--seed", 1,
                "--out", raw)
            run(ARGS.trajbench, "import", "--dataset", domain, "--raw", raw, "--task", "marginal",
                "--horizon", HORIZON, "--out", os.path.join(work, f"{domain}_val_marginal.cache"))
        config = {"suites": [{
            "name": SUITE, "description": "remote evaluation test",
            "task": "marginal", "horizon_steps": HORIZON,
            "id": {"name": "a2-val", "cache": "a2_val_marginal.cache"},
            "ood": {"name": "wo-val", "cache": "wo_val_marginal.cache"},
            "metric": "ood.minFDE6", "order": "asc", "metrics": METRICS}]}
        config_path = os.path.join(work, "suites.json")
        with open(config_path, "w", encoding="utf-8") as out:
            json.dump(config, out)
        db = os.path.join(work, "server.db")
        cls.token = run(ARGS.trajbench, "admin", "token", "create", "--db", db, "--user",
                        "remote-test").stdout.strip().splitlines()[-1]
        port_file = os.path.join(work, "port")
        cls.server = subprocess.Popen(
            [ARGS.trajbench, "serve", "--config", config_path, "--db", db, "--data-dir",
             os.path.join(work, "server"), "--address", "127.0.0.1:0", "--port-file", port_file],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        for _ in range(300):
            if os.path.exists(port_file) and os.path.getsize(port_file) > 0:
                break
            if cls.server.poll() is not None:
                raise AssertionError(f"trajbench serve exited: {cls.server.stderr.read()}")
            time.sleep(0.1)
        with open(port_file, encoding="utf-8") as port:
            cls.address = f"127.0.0.1:{port.read().strip()}"
        local = run(ARGS.trajbench, "eval", "--plugin", ARGS.plugin,
                    "--data", os.path.join(work, "a2_val_marginal.cache"),
                    "--data", os.path.join(work, "wo_val_marginal.cache"), "--format", "json")
        document = json.loads(local.stdout)
        cls.local = {"id": document["id"]["metrics"], "ood": document["ood"]["metrics"]}

    @classmethod
    def tearDownClass(cls):
        if cls.server is not None:
            cls.server.terminate()
            try:
                cls.server.wait(timeout=30)
            except subprocess.TimeoutExpired:
                cls.server.kill()

    def assert_same_metrics(self, remote, label):
        for split in ("id", "ood"):
            self.assertIn(split, remote, f"{label}: no {split} split in {remote}")
            for metric in METRICS:
                self.assertIn(metric, self.local[split], f"local eval lacks {split}.{metric}")
                want = self.local[split][metric]
                got = remote[split].get(metric)
                self.assertIsNotNone(got, f"{label}: {split}.{metric} missing")
                self.assertTrue(math.isclose(got, want, rel_tol=0.0, abs_tol=1e-9),
                                f"{label}: {split}.{metric} = {got}, local eval {want}")

    def test_python_client_matches_local_eval(self):
        result = run("/usr/bin/python3", ARGS.example, "--server", self.address, "--token",
                     self.token, "--suite", SUITE, "--trained-on", "a2-train")
        submission = json.loads(result.stdout)
        self.assertEqual(submission["status"], "SUBMISSION_STATUS_FINISHED")
        self.assertEqual(submission["kind"], "SUBMISSION_KIND_REMOTE")
        self.assert_same_metrics(submission_metrics(submission), "python client")

    def test_cpp_client_matches_local_eval(self):
        result = run(ARGS.trajbench, "remote-eval", "--server", self.address, "--token",
                     self.token, "--suite", SUITE, "--plugin", ARGS.plugin, "--format", "json",
                     "--trained-on", "a2-train")
        document = json.loads(result.stdout)
        self.assertEqual(document["status"], "finished")
        self.assert_same_metrics(submission_json_metrics(document), "trajbench remote-eval")

    def test_wrong_token_fails_with_the_code_name(self):
        result = run(ARGS.trajbench, "remote-eval", "--server", self.address, "--token",
                     "tb_not_a_token", "--suite", SUITE, "--plugin", ARGS.plugin, expect=3)
        self.assertIn("UNAUTHENTICATED", result.stderr)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--trajbench", required=True)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--example", required=True)
    parser.add_argument("--work", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest)


if __name__ == "__main__":
    main()
