"""CSP with a planning toolkit: the same loop, CheckLLM and SteerLLM; TaskLLM is told csp_toolkit's API
and its programs run with the toolkit mounted read-only in the sandbox (the sandbox's deliberate
extra path). CheckLLM's programs run exactly as in `csp`, without it."""

from __future__ import annotations

from pathlib import Path

import dspy

from csp import sandbox
from csp.methods.csp import CodeAsSymbolicPlanner
from csp.methods.registry import register_method
from csp.signatures import WritePlanner, with_toolkit


def toolkit_dir() -> str:
    """The folder of the installed csp_toolkit package (what the sandbox mounts)."""
    import csp_toolkit

    return str(Path(csp_toolkit.__file__).resolve().parent)


def toolkit_sandbox(base: sandbox.SandboxConfig | None = None) -> sandbox.SandboxConfig:
    """Sandbox settings that expose csp_toolkit, and only it, read-only to a program."""
    config = base or sandbox.SandboxConfig()
    return config.model_copy(update={"readonly_paths": [*config.readonly_paths, Path(toolkit_dir())]})


@register_method("csp_toolkit")
class CodeAsSymbolicPlannerWithToolkit(CodeAsSymbolicPlanner):
    """The CSP loop whose TaskLLM may call csp_toolkit (the roles of CSP)."""

    def planner_signature(self) -> type[dspy.Signature]:
        return with_toolkit(WritePlanner)

    def sandbox_config(self) -> sandbox.SandboxConfig:
        return toolkit_sandbox()
