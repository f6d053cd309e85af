"""End to end: the benchmark server and its command-line clients on loopback.

Synthesizes and imports small A2 and WO caches, writes a suites configuration (a marginal, a joint
and a sim-agents suite, ID = A2, OoD = WO, and an ID-only A2 suite at 6 s), starts `trajbench serve` on 127.0.0.1 port 0, creates
tokens with `trajbench admin`, then: submits every bundled baseline with `trajbench submit --wait`,
reads the leaderboards and the submissions with `trajbench leaderboard` and `trajbench status`,
checks that the server's numbers for constant velocity are exactly those of a local `trajbench
eval` on the same caches, that a wrong token is refused with UNAUTHENTICATED and a revoked one with
PERMISSION_DENIED, that `trajbench remote-eval` gives the same metrics, and that SIGTERM stops the
server with exit status 0.

Run by ctest (tests/e2e/CMakeLists.txt) with --trajbench BIN --lib-dir DIR --work DIR. A step skips
with a message only when a command it needs is not built into `trajbench` yet.
"""

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import unittest

ARGS = None
SCENES = 12
HORIZON = 41
SERVER = None      # the `trajbench serve` process
ADDRESS = None     # "127.0.0.1:PORT"
TOKEN = None       # a valid token of user "alice"
COMMANDS = {}      # command name -> available

MARGINAL = "a2-to-wo-marginal"
ID_ONLY = "a2-marginal-6s"  # A2 alone at 6 s: WO scenes have no 6 s futures
ID_ONLY_HORIZON = 60
JOINT = "a2-to-wo-joint"
SIM_AGENTS = "a2-to-wo-sim-agents"
SUITE_METRICS = {
    MARGINAL: ["minADE6", "minFDE6", "MR6", "minADE1", "minFDE1"],
    JOINT: ["minSADE6", "minSFDE6", "collision_rate", "offroad_rate"],
    SIM_AGENTS: ["metametric", "min_average_displacement_error", "diversity"],
}
SUITE_TASKS = {MARGINAL: "marginal", JOINT: "joint", SIM_AGENTS: "sim-agents"}
SUITE_ORDER = {MARGINAL: "asc", JOINT: "asc", SIM_AGENTS: "desc"}
# What `trajbench submit` sends where.
SUBMISSIONS = [("constant_velocity", MARGINAL), ("poly_kalman", MARGINAL),
               ("lane_follow", MARGINAL), ("lane_follow", JOINT), ("sim_sampler", SIM_AGENTS)]


def run(*command, expect=None, timeout=900):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True,
                            timeout=timeout, check=False)
    if expect is not None and result.returncode != expect:
        raise AssertionError(f"{' '.join(map(str, command))} exited {result.returncode}, "
                             f"expected {expect}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    return result


def available(name):
    """Whether `trajbench NAME` exists (a stub that registers nothing makes --help fail)."""
    if name not in COMMANDS:
        COMMANDS[name] = run(ARGS.trajbench, name, "--help").returncode == 0
    return COMMANDS[name]


def plugin(name):
    return os.path.join(ARGS.lib_dir, f"libtrajbench_{name}.so")


def cache(domain, task):
    return os.path.join(ARGS.work, f"{domain}_val_{task}.cache")


def id_only_cache():
    return os.path.join(ARGS.work, "a2_val_marginal_6s.cache")


def suites_config():
    suites = []
    for name, task in SUITE_TASKS.items():
        suite = {
            "name": name, "description": f"{task} at 4.1 s, ID = A2, OoD = WO (e2e test)",
            "task": task, "horizon_steps": HORIZON,
            "id": {"name": "a2-val", "cache": os.path.basename(cache("a2", task))},
            "ood": {"name": "wo-val", "cache": os.path.basename(cache("wo", task))},
            "metric": f"ood.{SUITE_METRICS[name][0]}", "order": SUITE_ORDER[name],
            "metrics": SUITE_METRICS[name],
            # A loaded test machine must not turn slow scenes into failures.
            "deadline_ms": 30000,
        }
        if task == "sim-agents":
            suite["num_modes"] = 32
        suites.append(suite)
    suites.append({
        "name": ID_ONLY, "description": "marginal at 6 s on A2 only (e2e test)",
        "task": "marginal", "horizon_steps": ID_ONLY_HORIZON,
        "id": {"name": "a2-val", "cache": os.path.basename(id_only_cache())},
        "metric": "id.minFDE6", "metrics": SUITE_METRICS[MARGINAL], "deadline_ms": 30000,
    })
    return {"suites": suites}


def admin(*arguments, expect=0):
    return run(ARGS.trajbench, "admin", "token", *arguments, "--db", db_path(), expect=expect)


def db_path():
    return os.path.join(ARGS.work, "server.db")


def read_text(path):
    with open(path) as text:
        return text.read()


def start_server():
    global SERVER, ADDRESS
    port_file = os.path.join(ARGS.work, "port")
    log = open(os.path.join(ARGS.work, "serve.log"), "w")
    # Every baseline is submitted at once: the per-user limits must let them all queue.
    command = [ARGS.trajbench, "serve", "--config", os.path.join(ARGS.work, "suites.json"),
               "--db", db_path(), "--data-dir", os.path.join(ARGS.work, "server"), "--address",
               "127.0.0.1:0", "--port-file", port_file, "--max-concurrent", 10,
               "--max-per-day", 1000]
    SERVER = subprocess.Popen([str(c) for c in command], stdout=log, stderr=subprocess.STDOUT)
    log.close()
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if SERVER.poll() is not None:
            raise AssertionError(f"trajbench serve exited {SERVER.returncode}:\n"
                                 + read_text(log.name))
        port = read_text(port_file).strip() if os.path.exists(port_file) else ""
        if port:
            ADDRESS = f"127.0.0.1:{int(port)}"
            return
        time.sleep(0.1)
    raise AssertionError("trajbench serve did not write its port file within 120 s")


def setUpModule():
    global TOKEN
    missing = [name for name in ("serve", "admin") if not available(name)]
    if missing:
        raise unittest.SkipTest(f"trajbench {' and '.join(missing)} not built yet: the server "
                                "tests are skipped")
    shutil.rmtree(ARGS.work, ignore_errors=True)
    os.makedirs(ARGS.work)
    for domain in ("a2", "wo"):
        raw = os.path.join(ARGS.work, "raw", domain)
        run(ARGS.trajbench, "synth", "--domain", domain, "--scenes", SCENES, "--seed", 3,
            "--out", raw, expect=0)
        for task in ("marginal", "joint", "sim-agents"):
            run(ARGS.trajbench, "import", "--dataset", domain, "--raw", raw, "--task", task,
                "--horizon", HORIZON, "--threads", 2, "--out", cache(domain, task), expect=0)
    run(ARGS.trajbench, "import", "--dataset", "a2", "--raw", os.path.join(ARGS.work, "raw", "a2"),
        "--task", "marginal", "--horizon", ID_ONLY_HORIZON, "--threads", 2, "--out",
        id_only_cache(), expect=0)
    with open(os.path.join(ARGS.work, "suites.json"), "w") as config:
        json.dump(suites_config(), config, indent=2)
    TOKEN = admin("create", "--user", "alice").stdout.strip()
    if not TOKEN:
        raise AssertionError("trajbench admin token create printed no token")
    start_server()


def tearDownModule():
    if SERVER is not None and SERVER.poll() is None:
        SERVER.kill()
        SERVER.wait()


def split_metrics(document, split):
    """The {metric: value} of `split` ("id" / "ood") in a result document: the shape of
    `trajbench eval` ({split: {metrics: {...}}}) or of a submission ({results: {split: ...}} or
    {results: [{split, metrics: [{name, value}]}]})."""
    for holder in (document, document.get("result", {}), document.get("submission", {})):
        if not isinstance(holder, dict):
            continue
        if isinstance(holder.get(split), dict) and "metrics" in holder[split]:
            metrics = holder[split]["metrics"]
        elif isinstance(holder.get("results"), dict) and split in holder["results"]:
            metrics = holder["results"][split]["metrics"]
        elif isinstance(holder.get("results"), list):
            matching = [r for r in holder["results"] if r.get("split") == split]
            if not matching:
                continue
            metrics = matching[0]["metrics"]
        else:
            continue
        if isinstance(metrics, list):
            return {m["name"]: m["value"] for m in metrics}
        return metrics
    raise AssertionError(f"no '{split}' metrics in {json.dumps(document)[:2000]}")


class ServerCli(unittest.TestCase):
    """The steps share the server; they run in the order of their names."""

    submitted = {}  # (plugin, suite) -> the submission document `submit --wait --json` printed

    def require(self, *names):
        missing = [name for name in names if not available(name)]
        if missing:
            self.skipTest(f"trajbench {' and '.join(missing)} not built yet")

    def leaderboard(self, suite, *extra, expect=0):
        return run(ARGS.trajbench, "leaderboard", "--server", ADDRESS, "--suite", suite, *extra,
                   expect=expect)

    def local_eval(self, name, task):
        result = run(ARGS.trajbench, "eval", "--plugin", plugin(name), "--data", cache("a2", task),
                     "--data", cache("wo", task), "--threads", 2, "--format", "json", expect=0)
        return json.loads(result.stdout)

    def test_01_submit_every_baseline_and_wait(self):
        self.require("submit")
        # The uploads run at once; the server queues them and each client follows its own.
        processes = {}
        for name, suite in SUBMISSIONS:
            processes[(name, suite)] = subprocess.Popen(
                [ARGS.trajbench, "submit", "--server", ADDRESS, "--token", TOKEN, "--plugin",
                 plugin(name), "--suite", suite, "--trained-on", "a2-train", "--metadata",
                 json.dumps({"test": "server_cli"}), "--wait", "--json"],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for key, process in processes.items():
            stdout, stderr = process.communicate(timeout=1800)
            self.assertEqual(process.returncode, 0, f"{key}\nstdout:\n{stdout}\nstderr:\n{stderr}")
            document = json.loads(stdout)
            self.assertEqual(document["status"], "finished", key)
            self.assertEqual(document["suite"], key[1])
            self.assertEqual(document["trained_on"], "a2-train")
            self.assertEqual(len(document["plugin_sha256"]), 64)
            for split in ("id", "ood"):
                result = document["results"][split]
                self.assertEqual(result["failed_scenes"], 0, f"{key} {split}")
                self.assertGreater(result["scenes"], 0, f"{key} {split}")
                for metric in SUITE_METRICS[key[1]]:
                    self.assertIn(metric, result["metrics"], f"{key} {split}")
            ServerCli.submitted[key] = document

    def test_02_leaderboards_list_every_submission_with_id_ood_and_delta(self):
        self.require("leaderboard")
        if len(ServerCli.submitted) != len(SUBMISSIONS):
            self.skipTest("the submissions did not all finish (see test_01)")
        for suite in SUITE_TASKS:
            board = json.loads(self.leaderboard(suite, "--json").stdout)
            self.assertEqual(board["suite"], suite)
            self.assertEqual(board["metric"], f"ood.{SUITE_METRICS[suite][0]}")
            self.assertEqual(board["order"], SUITE_ORDER[suite])
            expected = {doc["id"] for (name, s), doc in ServerCli.submitted.items() if s == suite}
            listed = {row["submission_id"] for row in board["rows"]}
            self.assertTrue(expected <= listed, f"{suite}: {expected} not all in {listed}")
            self.assertEqual(board["total"], len(board["rows"]))
            ranked = [row["ranked_value"] for row in board["rows"]]
            self.assertEqual(ranked, sorted(ranked, reverse=SUITE_ORDER[suite] == "desc"), suite)
            self.assertEqual([row["rank"] for row in board["rows"]],
                             list(range(1, len(board["rows"]) + 1)))
            for row in board["rows"]:
                self.assertEqual(list(row["metrics"]), SUITE_METRICS[suite], suite)
                for metric, cell in row["metrics"].items():
                    self.assertAlmostEqual(cell["delta"], cell["ood"] - cell["id"], places=12,
                                           msg=f"{suite} {row['name']} {metric}")
                    for side in ("id", "ood"):
                        low, high = cell[f"{side}_ci95"]
                        self.assertLessEqual(low, cell[side] + 1e-9)
                        self.assertGreaterEqual(high, cell[side] - 1e-9)
                self.assertEqual(row["ranked_value"],
                                 row["metrics"][SUITE_METRICS[suite][0]]["ood"], suite)
            table = self.leaderboard(suite).stdout
            self.assertIn(f"{SUITE_METRICS[suite][0]} OoD", table)
            markdown = self.leaderboard(suite, "--markdown").stdout
            self.assertIn(f"| {SUITE_METRICS[suite][0]} Delta |", markdown)
        # Paging: the second row alone.
        board = json.loads(self.leaderboard(MARGINAL, "--json").stdout)
        page = json.loads(self.leaderboard(MARGINAL, "--json", "--limit", 1, "--offset", 1).stdout)
        self.assertEqual([row["submission_id"] for row in page["rows"]],
                         [board["rows"][1]["submission_id"]])
        self.leaderboard(MARGINAL, "--order", "sideways", expect=2)

    def test_03_constant_velocity_equals_local_eval_exactly(self):
        self.require("leaderboard")
        key = ("constant_velocity", MARGINAL)
        if key not in ServerCli.submitted:
            self.skipTest("constant_velocity was not submitted (see test_01)")
        local = self.local_eval("constant_velocity", "marginal")
        served = ServerCli.submitted[key]
        board = json.loads(self.leaderboard(MARGINAL, "--json").stdout)
        row = [r for r in board["rows"] if r["submission_id"] == served["id"]][0]
        for split in ("id", "ood"):
            expected = split_metrics(local, split)
            self.assertEqual(served["results"][split]["scenes"], local[split]["scenes"])
            for metric in SUITE_METRICS[MARGINAL]:
                self.assertEqual(served["results"][split]["metrics"][metric], expected[metric],
                                 f"status {split} {metric}")
                self.assertEqual(row["metrics"][metric][split], expected[metric],
                                 f"leaderboard {split} {metric}")

    def test_04_status_shows_finished_submissions(self):
        self.require("status")
        if not ServerCli.submitted:
            self.skipTest("nothing was submitted (see test_01)")
        document = ServerCli.submitted[("lane_follow", MARGINAL)]
        shown = json.loads(run(ARGS.trajbench, "status", "--server", ADDRESS, document["id"],
                               "--json", expect=0).stdout)
        self.assertEqual(shown["status"], "finished")
        self.assertEqual(shown["results"]["id"]["metrics"], document["results"]["id"]["metrics"])
        self.assertEqual(shown["scenes"], [])
        per_scene = json.loads(run(ARGS.trajbench, "status", "--server", ADDRESS, document["id"],
                                   "--per-scene", "--json", expect=0).stdout)
        self.assertEqual(len(per_scene["scenes"]), document["results"]["id"]["scenes"])
        text = run(ARGS.trajbench, "status", "--server", ADDRESS, document["id"], expect=0).stdout
        self.assertTrue(text.startswith(f"submission {document['id']}  finished"), text)
        listed = json.loads(run(ARGS.trajbench, "status", "--server", ADDRESS, "--json",
                                expect=0).stdout)
        statuses = {s["id"]: s["status"] for s in listed["submissions"]}
        for doc in ServerCli.submitted.values():
            self.assertEqual(statuses.get(doc["id"]), "finished", doc["id"])
        table = run(ARGS.trajbench, "status", "--server", ADDRESS, expect=0).stdout
        self.assertIn("finished", table)
        missing = run(ARGS.trajbench, "status", "--server", ADDRESS, 999999, expect=3)
        self.assertIn("NOT_FOUND", missing.stderr)

    def test_05_wrong_token_is_unauthenticated(self):
        self.require("submit")
        result = run(ARGS.trajbench, "submit", "--server", ADDRESS, "--token", "tb_" + "0" * 64,
                     "--plugin", plugin("constant_velocity"), "--suite", MARGINAL, expect=3)
        self.assertIn("UNAUTHENTICATED", result.stderr)

    def test_06_revoked_token_is_permission_denied(self):
        self.require("submit")
        token = admin("create", "--user", "mallory", "--label", "revoked-by-test").stdout.strip()
        listed = json.loads(admin("list", "--json").stdout)
        entries = listed if isinstance(listed, list) else listed.get("tokens", [])
        ids = [entry.get("token_id", entry.get("id")) for entry in entries
               if entry.get("user") == "mallory"]
        self.assertEqual(len(ids), 1, listed)
        admin("revoke", ids[0])
        result = run(ARGS.trajbench, "submit", "--server", ADDRESS, "--token", token, "--plugin",
                     plugin("constant_velocity"), "--suite", MARGINAL, expect=3)
        self.assertIn("PERMISSION_DENIED", result.stderr)

    def test_07_remote_eval_gives_the_local_metrics(self):
        self.require("remote-eval")
        result = run(ARGS.trajbench, "remote-eval", "--server", ADDRESS, "--token", TOKEN,
                     "--suite", MARGINAL, "--plugin", plugin("constant_velocity"), "--format",
                     "json", expect=0)
        remote = json.loads(result.stdout)
        local = self.local_eval("constant_velocity", "marginal")
        for split in ("id", "ood"):
            expected = split_metrics(local, split)
            got = split_metrics(remote, split)
            for metric in SUITE_METRICS[MARGINAL]:
                self.assertTrue(math.isfinite(got[metric]), f"{split} {metric}")
                self.assertAlmostEqual(got[metric], expected[metric], places=9,
                                       msg=f"{split} {metric}")

    def test_08_id_only_suite_has_id_columns_only(self):
        self.require("submit", "leaderboard")
        result = run(ARGS.trajbench, "submit", "--server", ADDRESS, "--token", TOKEN, "--plugin",
                     plugin("constant_velocity"), "--suite", ID_ONLY, "--trained-on", "a2-train",
                     "--wait", "--json", expect=0)
        document = json.loads(result.stdout)
        self.assertEqual(document["status"], "finished")
        self.assertEqual(list(document["results"]), ["id"])
        local = json.loads(run(ARGS.trajbench, "eval", "--plugin", plugin("constant_velocity"),
                               "--data", id_only_cache(), "--threads", 2, "--format", "json",
                               expect=0).stdout)
        self.assertEqual(document["results"]["id"]["scenes"], local["scenes"])
        for metric in SUITE_METRICS[MARGINAL]:
            self.assertEqual(document["results"]["id"]["metrics"][metric],
                             local["metrics"][metric], metric)
        board = json.loads(self.leaderboard(ID_ONLY, "--json").stdout)
        self.assertEqual(board["metric"], "id.minFDE6")
        self.assertEqual(board["ood_split"], "")
        row = [r for r in board["rows"] if r["submission_id"] == document["id"]][0]
        self.assertEqual(row["ranked_value"], local["metrics"]["minFDE6"])
        for cell in row["metrics"].values():
            self.assertIsNone(cell["ood"])
            self.assertIsNone(cell["delta"])
        table = self.leaderboard(ID_ONLY).stdout
        self.assertIn("minFDE6 ID", table)
        self.assertNotIn("OoD", table)
        refused = self.leaderboard(ID_ONLY, "--metric", "ood.minFDE6", expect=3)
        self.assertIn("INVALID_ARGUMENT", refused.stderr)

    def test_09_unreachable_server_exits_3(self):
        self.require("leaderboard")
        # Port 1 on loopback: nothing listens there.
        result = run(ARGS.trajbench, "leaderboard", "--server", "127.0.0.1:1", "--suite",
                     MARGINAL, expect=3)
        self.assertIn("UNAVAILABLE", result.stderr)

    def test_10_sigterm_stops_the_server_with_exit_0(self):
        SERVER.send_signal(signal.SIGTERM)
        self.assertEqual(SERVER.wait(timeout=120), 0)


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
