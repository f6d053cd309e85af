#!/usr/bin/python3
"""Evaluates a constant-velocity model remotely: every output agent keeps its velocity and heading
of its last valid history step (the same model as the bundled constant_velocity plugin: a velocity
that is not finite falls back to the displacement from the previous valid step; a heading that is
not finite to the direction of travel). Prints the result as JSON.

    PYTHONPATH=build/python /usr/bin/python3 clients/python/examples/constant_velocity.py \
        --server 127.0.0.1:50051 --token tb_... --suite a2-to-wo-marginal
"""

import argparse
import json
import math
import sys

import numpy as np

from trajbench_client import RemoteEvaluationError, RemoteEvaluator


def agent_state(scene, agent):
    """Position, velocity, heading and time (s, t = 0 the current step) of the last valid step."""
    steps = scene.num_history_steps
    valid = np.flatnonzero(scene.valid[agent])
    if valid.size == 0:
        raise ValueError(f"agent index {agent}: no valid history step")
    last = int(valid[-1])
    position = scene.positions[agent, last]
    time = (last - steps + 1) * scene.dt
    velocity = scene.velocities[agent, last]
    if not np.all(np.isfinite(velocity)):
        velocity = np.zeros(2)
        if valid.size > 1:
            previous = int(valid[-2])
            velocity = (position - scene.positions[agent, previous]) / ((last - previous) * scene.dt)
            if not np.all(np.isfinite(velocity)):
                velocity = np.zeros(2)
    heading = scene.headings[agent, last]
    if not math.isfinite(heading):
        speed = math.hypot(velocity[0], velocity[1])
        heading = math.atan2(velocity[1], velocity[0]) if speed > 0.0 else 0.0
    return position, velocity, heading, time


def predict(scene):
    request = scene.request
    modes = request.num_modes if request.task == "sim-agents" else 1
    agents = len(request.output_agents)
    trajectories = np.zeros((modes, agents, request.horizon_steps, 3))
    for slot, agent in enumerate(request.output_agents):
        position, velocity, heading, time = agent_state(scene, int(agent))
        for step in range(request.horizon_steps):
            at = position + velocity * ((step + 1) * request.dt - time)
            trajectories[:, slot, step, 0] = at[0]
            trajectories[:, slot, step, 1] = at[1]
            trajectories[:, slot, step, 2] = heading
    return trajectories, np.full(modes, 1.0 / modes)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", required=True)
    parser.add_argument("--token", required=True)
    parser.add_argument("--suite", required=True)
    parser.add_argument("--trained-on", default="")
    parser.add_argument("--max-in-flight", type=int, default=16)
    args = parser.parse_args()
    evaluator = RemoteEvaluator(args.server, args.token, args.suite, name="constant_velocity_py",
                                version="1", trained_on=args.trained_on,
                                max_in_flight=args.max_in_flight)
    try:
        for scene in evaluator:
            try:
                trajectories, probabilities = predict(scene)
            except ValueError as error:
                scene.fail(f"scene {scene.scene_id}: {error}")
                continue
            scene.submit(trajectories, probabilities)
    except RemoteEvaluationError as error:
        print(f"constant_velocity.py: {error}", file=sys.stderr)
        return 3
    json.dump(evaluator.result, sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
