"""RemoteEvaluator: the client side of the RemoteEvaluate call as a Python iterator.

    evaluator = RemoteEvaluator("127.0.0.1:50051", token, "a2-to-wo-marginal", name="my-model")
    for scene in evaluator:
        scene.submit(trajectories, probabilities)   # or scene.fail("why")
    print(evaluator.result)

Iterating sends `start`, then yields one Scene per task the server sends. At most
`max_in_flight` scenes are unanswered at a time (the server caps the value): answer each scene
(submit or fail) before the server will send more. Scenes may be answered in any order, from any
thread. Iteration ends when the server has sent the result: `evaluator.result` is then the final
Submission as a dict (protobuf JSON names). A refused or failed call raises RemoteEvaluationError
with the gRPC status code name and the server's message.

Units: metres, m/s, radians, seconds, in the scene's map frame.
"""

import queue
import threading

import grpc
import numpy as np
from google.protobuf import json_format

from trajbench.v1 import service_pb2, service_pb2_grpc

_MAX_MESSAGE_BYTES = 64 << 20
_TASK_NAMES = {1: "marginal", 2: "joint", 3: "sim-agents"}


class RemoteEvaluationError(RuntimeError):
    """A RemoteEvaluate call the server refused or ended with an error."""

    def __init__(self, code, message):
        super().__init__(f"{code}: {message}")
        self.code = code
        self.message = message


class Request:
    """What the server asks for a scene: task ("marginal", "joint", "sim-agents"), horizon_steps,
    dt, num_modes (modes, or rollouts for sim agents), output_agents (agent indices in output
    order) and seed."""

    def __init__(self, message):
        self.task = _TASK_NAMES.get(message.task, "unspecified")
        self.horizon_steps = message.horizon_steps
        self.dt = message.dt
        self.num_modes = message.num_modes
        self.output_agents = np.asarray(message.output_agents, dtype=np.int64)
        self.seed = message.seed


class Scene:
    """One scene task. Arrays (A agents, T = num_history_steps history steps, the last one the
    current step): positions [A, T, 2], velocities [A, T, 2], headings [A, T], valid [A, T] bool,
    ids [A] int64, types (list of A names, e.g. "vehicle"), target_agents (indices), map (list of
    dicts: id, type, points [N, 2]), dt, scene_id, split ("id", "ood", ...) and request."""

    def __init__(self, evaluator, task):
        self._evaluator = evaluator
        self._answered = False
        self.sequence = task.sequence
        self.split = task.split
        message = task.scene
        self.scene_id = message.scene_id
        self.source = message.source
        self.dt = message.dt
        self.current_step = message.current_step
        self.num_history_steps = message.num_history_steps
        steps = message.num_history_steps
        agents = message.agents
        count = len(agents)
        self.positions = np.array([a.positions for a in agents], dtype=np.float64).reshape(
            count, steps, 2)
        self.velocities = np.array([a.velocities for a in agents], dtype=np.float64).reshape(
            count, steps, 2)
        self.headings = np.array([a.headings for a in agents], dtype=np.float64).reshape(
            count, steps)
        self.valid = np.array([a.valid for a in agents], dtype=bool).reshape(count, steps)
        self.ids = np.array([a.id for a in agents], dtype=np.int64)
        self.types = [a.type for a in agents]
        self.target_agents = np.asarray(message.target_agents, dtype=np.int64)
        self.map = [{"id": e.id, "type": e.type,
                     "points": np.asarray(e.points, dtype=np.float64).reshape(-1, 2)}
                    for e in message.map]
        self.request = Request(task.request)

    def submit(self, trajectories, probabilities=None):
        """trajectories [M, A', H, 3] (x, y, heading) for the request's output agents in its
        order; probabilities [M] (sim agents: may be omitted, rollouts are equally likely)."""
        trajectories = np.asarray(trajectories, dtype=np.float64)
        if trajectories.ndim != 4 or trajectories.shape[3] != 3:
            raise ValueError(f"scene {self.scene_id}: trajectories of shape {trajectories.shape}, "
                             "[modes, agents, steps, 3] expected")
        answer = service_pb2.ScenePrediction(sequence=self.sequence)
        prediction = answer.prediction
        prediction.agents.extend(int(a) for a in self.request.output_agents)
        prediction.num_modes = trajectories.shape[0]
        prediction.num_steps = trajectories.shape[2]
        prediction.values.extend(trajectories.ravel().tolist())
        if probabilities is not None:
            prediction.probabilities.extend(
                np.asarray(probabilities, dtype=np.float64).ravel().tolist())
        elif self.request.task != "sim-agents":
            raise ValueError(f"scene {self.scene_id}: probabilities are required for "
                             f"{self.request.task} predictions")
        self._send(answer)

    def fail(self, text):
        """Reports that the model could not predict this scene (a failed scene, with the text)."""
        self._send(service_pb2.ScenePrediction(sequence=self.sequence, error=str(text) or "failed"))

    def _send(self, answer):
        if self._answered:
            raise RuntimeError(f"scene {self.scene_id}: already answered")
        self._answered = True
        self._evaluator._send(service_pb2.RemoteClientMessage(prediction=answer))


class RemoteEvaluator:
    """Evaluates the caller's model on `suite` of the server at `server` ("host:port")."""

    def __init__(self, server, token, suite, name="python-client", version="", trained_on="",
                 parameter_count=0, max_in_flight=16, metadata_json="{}"):
        self._server = server
        self._token = token
        self._start = service_pb2.RemoteStart(
            suite=suite, name=name, version=version, trained_on=trained_on,
            parameter_count=parameter_count, metadata_json=metadata_json,
            max_in_flight=max_in_flight)
        self._outgoing = queue.Queue()
        self._closed = threading.Event()
        self.accepted = None
        self.progress = None
        self.result = None

    def _send(self, message):
        if not self._closed.is_set():
            self._outgoing.put(message)

    def _requests(self):
        yield service_pb2.RemoteClientMessage(start=self._start)
        while True:
            message = self._outgoing.get()
            if message is None:
                return
            yield message

    def __iter__(self):
        options = [("grpc.max_send_message_length", _MAX_MESSAGE_BYTES),
                   ("grpc.max_receive_message_length", _MAX_MESSAGE_BYTES)]
        with grpc.insecure_channel(self._server, options=options) as channel:
            stub = service_pb2_grpc.BenchmarkStub(channel)
            call = stub.RemoteEvaluate(self._requests(),
                                       metadata=[("authorization", f"Bearer {self._token}")])
            try:
                for message in call:
                    kind = message.WhichOneof("message")
                    if kind == "task":
                        yield Scene(self, message.task)
                    elif kind == "accepted":
                        self.accepted = json_format.MessageToDict(message.accepted)
                    elif kind == "progress":
                        self.progress = json_format.MessageToDict(message.progress)
                    elif kind == "result":
                        self.result = json_format.MessageToDict(message.result)
                        self._finish()
            except grpc.RpcError as error:
                raise RemoteEvaluationError(error.code().name, error.details()) from None
            finally:
                self._finish()
                if self.result is None:
                    call.cancel()
        if self.result is None:
            raise RemoteEvaluationError("UNKNOWN", "the server ended the call without a result")

    def _finish(self):
        if not self._closed.is_set():
            self._closed.set()
            self._outgoing.put(None)
