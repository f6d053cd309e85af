"""trajbench_client: evaluate a model on this machine against a trajbench server's suite.

The server streams each scene's input (never its future); the model answers with predictions;
the server scores them and reports the result. See RemoteEvaluator.
"""

from trajbench_client.remote_evaluator import RemoteEvaluationError, RemoteEvaluator, Request, Scene

__all__ = ["RemoteEvaluationError", "RemoteEvaluator", "Request", "Scene"]
