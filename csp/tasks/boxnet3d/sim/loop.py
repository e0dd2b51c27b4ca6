"""The closed loop of one trial: perceive, prompt, plan, execute with slips, re-plan, until done."""

from __future__ import annotations

import random
import time
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel

from csp.tasks.base import ParseError, Planner, PlanRequest, Task, TrialRecord, get_task
from csp.tasks.boxnet3d.models import DONE, OFF, Boxnet3dInstance, PickPlace
from csp.tasks.boxnet3d.rules import problem_of
from csp.tasks.boxnet3d.sim.executor import Executor
from csp.tasks.boxnet3d.sim.frames import FrameRecorder
from csp.tasks.boxnet3d.sim.perception import Perception, observe, perceived_instance
from csp.tasks.boxnet3d.sim.scene import Scene


class StepLog(BaseModel):
    """One event of a trial: a planner call or an executed / refused / slipped action."""

    kind: Literal["plan", "action"]
    text: str
    status: str
    code: str = "ok"
    reason: str = ""
    sim_time: float


class TrialResult(TrialRecord):
    """The record of one closed-loop trial."""

    instance_id: str
    arms: int
    perception: str
    actions_used: int
    replans: int
    slips: int
    refusals: int
    reference_cost: float | None
    log: list[StepLog]
    sim_seconds: float
    wall_seconds: float
    frames: list[str] = []
    gif: str | None = None


def all_in_bowls(instance: Boxnet3dInstance) -> bool:
    return all(z == DONE for z in problem_of(instance).start.values())


def run_trial(instance: Boxnet3dInstance, plan_fn: Planner, *, perception: Perception = "state",
              slip_prob: float = 0.1, max_steps: int = 60, max_plans: int | None = None, seed: int | None = None,
              forced_slips: tuple[int, ...] = (), frames_dir: Path | str | None = None, frame_every: int = 24,
              gui: bool = False) -> TrialResult:
    """Run `plan_fn` (the scene and its prompt -> answer text) in closed loop on the PyBullet scene of `instance`.

    Actions run in order; after a slip or a refused action the scene is perceived again and
    `plan_fn` asked anew. Success is judged on the true simulator poses. `max_steps` bounds the
    executed actions, `max_plans` the planner calls (default `max_steps`). Slips are drawn from
    `random.Random(seed)` (default the instance seed); `forced_slips` lists action indices that
    slip regardless.
    """
    if perception not in ("state", "camera"):
        raise ValueError(f"unknown perception {perception!r}; use 'state' or 'camera'")
    task = get_task("boxnet3d")
    wall0 = time.perf_counter()
    max_plans = max_steps if max_plans is None else max_plans
    log: list[StepLog] = []
    used = plans = slips = refusals = 0
    scene = Scene(instance, gui=gui)
    recorder = FrameRecorder(scene, Path(frames_dir), frame_every) if frames_dir is not None else None
    executor = Executor(scene, random.Random(instance.seed if seed is None else seed), slip_prob,
                        frozenset(forced_slips), on_step=recorder.on_step if recorder else None)
    try:
        if recorder:
            recorder.capture()
        while True:
            reason = _stop_reason(executor, used, plans, max_steps, max_plans)
            if reason is not None:
                break
            plans += 1
            actions = _ask(task, instance, scene, perception, plan_fn, log)
            if actions is None:
                continue
            for act in actions:
                if used >= max_steps:
                    break
                out = executor.pick_place(act)
                log.append(StepLog(kind="action", text=act.text(), status=out.status, code=out.code,
                                   reason=out.reason, sim_time=scene.sim_seconds))
                if out.status == "refused":
                    refusals += 1
                    break
                used += 1
                if out.status == "slipped":
                    slips += 1
                    break
        success = all_in_bowls(executor.true_instance())
        gif = recorder.finish() if recorder else None
        return TrialResult(
            instance_id=instance.id, arms=len(instance.arms), perception=perception, success=success,
            actions_used=used, replans=max(plans - 1, 0), slips=slips, refusals=refusals,
            reference_cost=instance.reference.cost if instance.reference else None, reason=reason, log=log,
            sim_seconds=round(scene.sim_seconds, 4), wall_seconds=round(time.perf_counter() - wall0, 3),
            frames=[str(p) for p in recorder.paths] if recorder else [], gif=str(gif) if gif else None,
        )
    finally:
        scene.close()


def _stop_reason(executor: Executor, used: int, plans: int, max_steps: int, max_plans: int) -> str | None:
    """Why the trial ends before the next planner call (done, a box lost, a limit reached), or None to go on."""
    if all_in_bowls(executor.true_instance()):
        return "every box is in its bowl"
    lost = sorted(b for b, z in problem_of(executor.true_instance()).start.items() if z == OFF)
    if lost:
        return f"{', '.join(lost)} lies outside every zone, out of every arm's reach (or was not seen)"
    if used >= max_steps:
        return f"step limit reached ({max_steps} actions)"
    if plans >= max_plans:
        return f"planning limit reached ({max_plans} planner calls)"
    return None


def _ask(task: Task[Any, Any], instance: Boxnet3dInstance, scene: Scene, perception: Perception, plan_fn: Planner,
         log: list[StepLog]) -> list[PickPlace] | None:
    """One planning round on the scene as perceived now: the plan's actions, or None (logged) when the planner
    failed or its answer holds no action."""
    seen = perceived_instance(instance, observe(scene, perception))
    try:
        # The planner is asked about the scene as it is now, with no reference plan from the start;
        # the caller marks it for whoever looks up the instance under evaluation (the oracle).
        answer = plan_fn(PlanRequest(scene=seen.model_copy(update={"reference": None}), prompt=task.prompt(seen)))
    except Exception as exc:  # a planner's failure is a failed planning round, not a crashed trial
        log.append(StepLog(kind="plan", text="", status="error", code="planner_error",
                           reason=f"{type(exc).__name__}: {exc}", sim_time=scene.sim_seconds))
        return None
    plan = task.parse(answer if isinstance(answer, str) else str(answer))
    if isinstance(plan, ParseError) or not plan.actions:
        msg = plan.message if isinstance(plan, ParseError) else "the plan has no actions"
        log.append(StepLog(kind="plan", text="", status="unusable", code="malformed", reason=msg,
                           sim_time=scene.sim_seconds))
        return None
    log.append(StepLog(kind="plan", text="\n".join(a.text() for a in plan.actions), status="planned",
                       sim_time=scene.sim_seconds))
    return plan.actions
