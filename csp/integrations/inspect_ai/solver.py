"""csp's methods as inspect solvers: the CSP loop (`csp_solver()`) and any registered baseline
(`csp_method_solver("code_answer")`), each role asking the model inspect hands it.

A method's roles are inspect model roles of the same names (task, check, steer: `--model-role check=...`), the
eval's model where none is given. Programs the method writes run in csp's sandbox, as in `python -m csp`. The
method's answer is the sample's completion; its whole result (rounds, programs, executions, verdicts of CheckLLM
and SteerLLM) goes to the sample's store for the scorer and for `inspect view`.
"""

from __future__ import annotations

from typing import Any

import anyio.to_thread
import dspy
from dspy.adapters.chat_adapter import ChatAdapter
from inspect_ai.model import ModelOutput, get_model
from inspect_ai.solver import Generate, Solver, TaskState, solver

from csp.context import evaluating
from csp.integrations.inspect_ai.engine import inspect_lm
from csp.integrations.inspect_ai.samples import origin_of, resolve
from csp.integrations.inspect_ai.scorer import RESULT_KEY
from csp.methods import build_method, role_of
from csp.methods.result import MethodResult
from csp.run.labels import method_label

# The methods that plan from the question alone; the closed-loop ones need csp's runner and are left to it.
OPEN_LOOP_KINDS = ("csp", "csp_toolkit", "only_question", "code_answer", "code_answer_toolkit", "code_interpreter",
                   "hmas2")


def method_config(method: str, settings: dict[str, Any]) -> dict[str, Any]:
    """A conf/method entry's settings with the solver's own over them."""
    from csp.run.compose import method_entry

    config = {**method_entry(method), **settings}
    config.setdefault("name", method)
    if str(config.get("kind") or config["name"]) not in OPEN_LOOP_KINDS:
        raise ValueError(f"method {method!r} does not run as an inspect solver; choose one of: {', '.join(OPEN_LOOP_KINDS)}")
    return config


@solver
def csp_method_solver(method: str = "csp", **settings: Any) -> Solver:
    """Run a csp method on the sample's instance; `settings` override its conf/method entry (e.g. max_rounds=5)."""
    config = method_config(method, settings)
    label = method_label(config)

    async def solve(state: TaskState, generate: Generate) -> TaskState:
        task, instance = resolve(origin_of(state.metadata))
        program = build_method(config, task)
        lms = {role: inspect_lm(get_model(role=role, default=get_model())) for role in ("task", "check", "steer")}
        for name, predictor in program.named_predictors():
            predictor.lm = lms[role_of(program, name)]
        question = state.input_text

        def run() -> MethodResult:
            with dspy.context(lm=lms["task"], adapter=ChatAdapter()), evaluating(instance):
                result: MethodResult = program(question=question, problem=instance)
                return result

        result = await anyio.to_thread.run_sync(run)
        state.store.set(RESULT_KEY, result.model_dump(mode="json"))
        state.metadata["method_label"] = label
        state.output = ModelOutput.from_content(model=str(get_model()), content=result.answer)
        return state

    return solve


@solver
def csp_solver(**settings: Any) -> Solver:
    """The Code-as-Symbolic-Planner loop (TaskLLM, CheckLLM, SteerLLM) as an inspect solver."""
    return csp_method_solver("csp", **settings)
