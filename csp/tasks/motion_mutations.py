"""Canonical mutations of a valid motion plan, one broken rule each, for every motion task
(see `csp.tasks.mutation`; each motion family's `mutations` module offers these)."""

from __future__ import annotations

import json

from csp.tasks.motion_rules import MotionInstance, MotionPlan
from csp.tasks.mutation import Mutation

Trajectory = list[tuple[float, float, float]]


def canonical_mutations(instance: MotionInstance, plan: MotionPlan) -> list[Mutation]:
    """The first robot's trajectory broken in each way the rules name that a change of one trajectory
    can break for sure, and a robot missing or unknown."""
    trajs = dict(plan.trajectories)
    name = next(iter(instance.robots))
    traj = trajs.get(name)
    if not traj:
        return []

    def answer(changed: Trajectory | None, extra: dict[str, Trajectory] | None = None) -> str:
        """The plan with the first robot's trajectory changed (None: left out) and `extra` ones added."""
        out = {**trajs, **(extra or {})}
        if changed is None:
            del out[name]
        else:
            out[name] = changed
        return json.dumps({n: [list(w) for w in t] for n, t in out.items()})

    x, y, t0 = traj[0]
    end = traj[-1]
    late = max(end[2], instance.t_max) + 1.0
    return [
        Mutation(what=f"{name} has no trajectory", code="missing_robot", robot=name, answer=answer(None)),
        Mutation(what="a robot the instance lacks moves too", code="unknown_robot",
                 answer=answer(traj, {"no_such_robot": traj})),
        Mutation(what=f"{name} starts a second late", code="late_start", step=0, robot=name, time=t0 + 1.0,
                 answer=answer([(wx, wy, wt + 1.0) for wx, wy, wt in traj])),
        Mutation(what=f"{name} starts a metre from its start", code="start_mismatch", step=0, robot=name, time=t0,
                 answer=answer([(x + 1.0, y, t0), *traj[1:]])),
        Mutation(what=f"{name} never leaves its start", code="goal_missed", step=0, robot=name, time=t0,
                 answer=answer(traj[:1])),
        Mutation(what=f"{name} waits at its goal past the time limit", code="time_limit", step=len(traj),
                 robot=name, time=late, answer=answer([*traj, (end[0], end[1], late)])),
        Mutation(what=f"{name} runs its path a thousand times faster", code="speed_limit", robot=name,
                 answer=answer([(wx, wy, wt / 1000) for wx, wy, wt in traj])),
    ]
