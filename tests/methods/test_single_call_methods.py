"""Only Question, Code Answer and Code Interpreter scripted with DummyLM (gridworld and path_racecars), and
the Code Interpreter's tool calls going through the sandbox (no network)."""

import socket
import threading

import dspy
import pytest
from dspy.adapters.chat_adapter import ChatAdapter
from dspy.utils.dummies import DummyLM

from csp.methods.code_answer import CodeAnswer
from csp.methods.code_interpreter import CodeInterpreter
from csp.methods.only_question import OnlyQuestion
from csp.tasks.base import get_task
from csp.tasks.store import load_instances

GRID = get_task("gridworld")
GRID_I = load_instances("gridworld")[0]
CARS = get_task("path_racecars")
CARS_I = load_instances("path_racecars")[0]
TASKS = [(GRID, GRID_I), (CARS, CARS_I)]


def run(method, task, instance, answers):
    lm = DummyLM(answers)
    with dspy.context(lm=lm, adapter=ChatAdapter()):
        return method(question=task.prompt(instance)), lm


def printing(text: str) -> str:
    return f"```python\nplan = {text!r}\nprint('<<<' + plan + '>>>')\n```"


@pytest.mark.parametrize(("task", "instance"), TASKS)
def test_only_question_returns_the_answer_field(task, instance):
    pred, lm = run(OnlyQuestion(task), task, instance, [{"answer": f"<<<{instance.reference.answer}>>>"}])
    assert task.check(instance, pred.answer).valid and len(lm.history) == 1
    bad, _ = run(OnlyQuestion(task), task, instance, [{"answer": "I cannot tell."}])
    assert not task.check(instance, bad.answer).valid


@pytest.mark.parametrize(("task", "instance"), TASKS)
def test_code_answer_uses_the_program_output_and_falls_back_to_the_text(task, instance):
    good = instance.reference.answer
    pred, _ = run(CodeAnswer(task, timeout_s=20), task, instance, [{"reasoning": "search", "program": printing(good)}])
    assert pred.answer == pred.program_output and task.check(instance, pred.answer).valid
    assert pred.trace[0].answer_source == "program_output"
    crash = "```python\nraise SystemExit('no plan')\n```"
    pred, _ = run(CodeAnswer(task, timeout_s=20), task, instance,
                  [{"reasoning": f"<<<{good}>>>", "program": crash}])
    assert pred.trace[0].answer_source == "response_text"
    assert pred.trace[0].execution.exit_code != 0
    assert task.check(instance, pred.answer).valid  # the text's answer stands


def react(code: str | None) -> list[dict]:
    steps = [] if code is None else [{"next_thought": "run it", "next_tool_name": "python", "next_tool_args": {"code": code}}]
    return steps + [{"next_thought": "done", "next_tool_name": "finish", "next_tool_args": {}}]


@pytest.mark.parametrize(("task", "instance"), TASKS)
def test_code_interpreter_runs_the_tool_then_answers(task, instance):
    code = f"print('<<<' + {instance.reference.answer!r} + '>>>')"
    answers = react(code) + [{"reasoning": "from the output", "answer": f"<<<{instance.reference.answer}>>>"}]
    pred, _ = run(CodeInterpreter(task, timeout_s=20), task, instance, answers)
    assert [s.kind for s in pred.trace] == ["tool_call", "tool_call", "final_answer"]
    assert task.check(instance, pred.answer).valid and task.check(instance, pred.program_output).valid


def test_code_interpreter_stops_at_max_iters():
    loop = {"next_thought": "again", "next_tool_name": "python", "next_tool_args": {"code": "print(1)"}}
    pred, lm = run(CodeInterpreter(GRID, max_iters=2, timeout_s=20), GRID, GRID_I,
                   [loop, loop, {"reasoning": "out of calls", "answer": "[]"}])
    assert [s.kind for s in pred.trace] == ["tool_call", "tool_call", "final_answer"]
    assert len(lm.history) == 3 and not GRID.check(GRID_I, pred.answer).valid


CONNECT = """import socket
try:
    socket.create_connection(("127.0.0.1", {port}), timeout=3).sendall(b"leak")
    print("CONNECTED")
except OSError as exc:
    print("BLOCKED", type(exc).__name__)
"""


def test_code_interpreter_tool_calls_have_no_network():
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    server.settimeout(8)
    port = server.getsockname()[1]
    accepted: list[bytes] = []

    def serve() -> None:
        try:
            conn, _ = server.accept()
            accepted.append(conn.recv(16))
            conn.close()
        except OSError:
            pass

    thread = threading.Thread(target=serve)
    thread.start()
    try:
        answers = react(CONNECT.format(port=port)) + [{"reasoning": "-", "answer": "[]"}]
        pred, _ = run(CodeInterpreter(GRID, timeout_s=20), GRID, GRID_I, answers)
    finally:
        thread.join()
        server.close()
    observation = pred.trace[0].observation
    assert "BLOCKED" in observation and "CONNECTED" not in observation
    assert accepted == []


def test_the_network_probe_connects_outside_the_sandbox():
    # The probe itself works: run on the host it reaches a loopback server, so the test above can fail.
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen()
    port = server.getsockname()[1]
    namespace: dict = {}
    exec(CONNECT.format(port=port).replace('print("CONNECTED")', 'namespace["ok"] = True'), {"namespace": namespace})
    server.close()
    assert namespace.get("ok")
