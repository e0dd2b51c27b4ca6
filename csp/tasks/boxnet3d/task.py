"""BoxNet in 3D (`boxnet3d`): arms in a row move colour boxes into same-colour bowls via border zones.

The symbolic model is a region graph: every arm reaches its own region and the border zones it
shares with its neighbours. `pick_place(arm, box, destination)` moves one box from the zone it
lies in to a bowl or a border zone; the arm must reach both. A box in the bowl of its colour is
done. The physical scene, execution with slips and perception live in `csp.tasks.boxnet3d.sim`;
`Boxnet3dTask.run_trial` runs the closed loop there.

Validator codes (the first violated rule is reported):
- `unknown_arm`, `unknown_box`, `unknown_destination`: a name the instance does not have.
- `not_a_destination`: the destination is a region; boxes go into a bowl or onto a border zone.
- `box_already_in_bowl`: the box is done and may not be moved again.
- `box_unreachable`: the box lies outside every zone (only after a slip in the closed loop, or when the camera missed it).
- `box_out_of_reach`: the arm cannot reach the zone the box lies in.
- `destination_out_of_reach`: the arm cannot reach the destination zone or bowl.
- `wrong_bowl`: the bowl's colour differs from the box's.
- `no_move`: the destination border is the zone the box already lies in.
- `border_full`: the border zone already holds `border_capacity` boxes.
- `goal_not_reached`: the plan ends with a box outside its bowl.

Answers are read before any rule: `pick_place(arm, box, destination)` calls, else a JSON or
Python-literal list of actions (objects with `arm`, `box`, `destination`, or triples); a repeated
key is `duplicate_key`. Names are read NFKC-normalised, unquoted and in any case (`ARM_2`,
`'box_red'` and full-width letters name `arm_2`, `box_red`); rules compare those names.

Scorings: `strict` fails at the first illegal action. `paper` follows the published BoxNet
checker's leniency: illegal actions are skipped, the rest apply in order, and the plan succeeds
if every box ends in its bowl.

Reference: each action moves exactly one box, so the sum over boxes of the shortest path (in
actions) from the box's zone to its bowl on the region graph is a lower bound on the plan
length. Executing those paths box after box attains it unless a border overflows; a box's path
only passes through a border transiently, and generated instances hold at most
`capacity - 2` boxes per border, so capacity never binds and the plan is optimal (proven).

Modules: `models` (the data), `rules` (the region graph and the validator), `prompt` (the prompt
text, the scene read back from it, the answer's reading), `generator`, `solver` (the reference);
this one holds the task class.
"""

from __future__ import annotations

import time
from typing import Any, ClassVar

from pydantic import BaseModel

from csp.tasks.base import (
    Action,
    ClosedLoopTask,
    FamilyOffers,
    IllegalAction,
    Instance,
    MysteryTask,
    ParseError,
    Plan,
    Planner,
    Reference,
    Scoring,
    StepwiseTask,
    Task,
    TaskSpec,
    TrialRecord,
    Verdict,
    register,
)
from csp.tasks.boxnet3d.generator import generate_instance
from csp.tasks.boxnet3d.models import (
    DONE,
    Boxnet3dInstance,
    Boxnet3dLimits,
    Boxnet3dPlan,
    Boxnet3dTier,
    PickPlace,
    TrialOptions,
)
from csp.tasks.boxnet3d.prompt import format_actions, parse_plan, prompt_text
from csp.tasks.boxnet3d.rules import apply_action, check_action, problem_of, validate_problem
from csp.tasks.boxnet3d.solver import reference_actions
from csp.tasks.offers import Bench, Drawing, MutationHook


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.boxnet3d import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.boxnet3d import mutations

    return mutations.canonical_mutations


def _bench() -> Bench:
    from csp.tasks.boxnet3d import bench

    return bench


@register
class Boxnet3dTask(Task[Boxnet3dInstance, Boxnet3dPlan], StepwiseTask[Boxnet3dInstance],
                   ClosedLoopTask[Boxnet3dInstance], MysteryTask[Boxnet3dInstance]):
    """BoxNet on a PyBullet table: generator, prompt, parser, region-graph validator, reference planner."""

    name: ClassVar[str] = "boxnet3d"
    title: ClassVar[str] = "BoxNet3D"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, bench=_bench)
    instance_model: ClassVar[type[Instance]] = Boxnet3dInstance
    plan_model: ClassVar[type[Plan]] = Boxnet3dPlan
    tier_model: ClassVar[type[BaseModel]] = Boxnet3dTier
    limits_model: ClassVar[type[BaseModel]] = Boxnet3dLimits
    step_limit: ClassVar[int] = 50
    trial_options_model: ClassVar[type[BaseModel]] = TrialOptions

    # -- generation ----------------------------------------------------------------------------

    def symmetry_key(self, instance: Boxnet3dInstance) -> str:
        """Each box's start with the bowls of its colour, without the colour and box names (arms and
        zones keep theirs: they are places in the row, not interchangeable names)."""
        pairs = sorted(repr((b.position, sorted((w.center, w.radius) for w in instance.bowls.values()
                                                if w.color == b.color)))
                       for b in instance.boxes.values())
        rest = instance.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "boxes", "bowls"})
        return repr((pairs, sorted(repr(x) for x in rest.items())))

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> Boxnet3dInstance:
        return generate_instance(spec, tier, seed, instance_id)

    # -- question and answer ---------------------------------------------------------------------
    def mystery_vocabulary(self, instance: Boxnet3dInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "bowl", "table", "region", "border", "zone", "workspace", "pick", "place", "put",
                "colour", *sorted({b.color for b in instance.boxes.values()})]

    def prompt(self, instance: Boxnet3dInstance) -> str:
        return prompt_text(instance)

    def parse(self, text: str) -> Boxnet3dPlan | ParseError:
        return parse_plan(text)

    def validate(self, instance: Boxnet3dInstance, plan: Boxnet3dPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        try:
            return validate_problem(problem_of(instance), plan.actions, Scoring(scoring))
        except Exception as exc:  # malformed instance data must still give a verdict
            return Verdict.fail("validator_error", f"{type(exc).__name__}: {exc}")

    def solve(self, instance: Boxnet3dInstance, budget_s: float | None = None) -> Reference:
        t0 = time.perf_counter()
        p = problem_of(instance)
        actions, bound = reference_actions(p)
        verdict = validate_problem(p, actions)
        return Reference(
            answer=format_actions(actions), cost=float(len(actions)), lower_bound=float(bound),
            bound_method="sum of per-box shortest paths on the region graph (each action moves one box)",
            proven=verdict.valid and len(actions) == bound, solver="networkx BFS per box",
            seconds=round(time.perf_counter() - t0, 4),
        )

    def format_answer(self, instance: Boxnet3dInstance, plan: Boxnet3dPlan) -> str:
        return format_actions(plan.actions)

    # -- closed loop -------------------------------------------------------------------------
    def run_trial(self, instance: Boxnet3dInstance, planner: Planner, options: BaseModel) -> TrialRecord:
        """Plan, execute in PyBullet, perceive and re-plan until done; see `csp.tasks.boxnet3d.sim.loop`."""
        from csp.tasks.boxnet3d.sim.loop import run_trial  # PyBullet loads only when a trial runs

        chosen = options if isinstance(options, TrialOptions) else TrialOptions.model_validate(options.model_dump())
        return run_trial(instance, planner, **chosen.model_dump())

    def trial_verdict(self, instance: Boxnet3dInstance, trial: TrialRecord) -> Verdict:
        """Success is the simulator's: every box truly in its bowl; cost is the actions executed."""
        from csp.tasks.boxnet3d.sim.loop import TrialResult

        if not isinstance(trial, TrialResult):
            raise TypeError(f"a boxnet3d trial has a TrialResult, not a {type(trial).__name__}")
        result = trial
        if not result.success:
            return Verdict.fail("trial_failed", result.reason, actions=float(result.actions_used),
                                replans=float(result.replans))
        metrics = {"cost": float(result.actions_used), "replans": float(result.replans),
                   "slips": float(result.slips)}
        if result.reference_cost:
            metrics["reference_cost"] = float(result.reference_cost)
            metrics["ratio"] = result.actions_used / result.reference_cost
        return Verdict.ok(result.reason or "closed-loop trial succeeded", **metrics)

    # -- incremental interface ---------------------------------------------------------------------
    def initial_state(self, instance: Boxnet3dInstance) -> tuple[tuple[str, str], ...]:
        return tuple(sorted(problem_of(instance).start.items()))

    def legal_actions(self, instance: Boxnet3dInstance, state: Any) -> list[Action]:
        p, s = problem_of(instance), dict(state)
        dests = sorted(z for z, k in p.zone_kind.items() if k == "border") + sorted(p.bowl_zone)
        out = []
        for arm in sorted(p.reach):
            for box in sorted(s):
                for dest in dests:
                    act = PickPlace(arm=arm, box=box, destination=dest)
                    if check_action(p, s, act) is None:
                        out.append(Action(text=act.text(), robot=arm, data=act.model_dump()))
        return out

    def apply_step(self, instance: Boxnet3dInstance, state: Any, actions: list[Action]) -> Any:
        p, s = problem_of(instance), dict(state)
        for a in actions:
            act = PickPlace.model_validate(a.data) if isinstance(a.data, dict) else self._one(a.text)
            err = check_action(p, s, act)
            if err is not None:
                raise IllegalAction(*err)
            s = apply_action(p, s, act)
        return tuple(sorted(s.items()))

    def _one(self, text: str) -> PickPlace:
        plan = self.parse(text)
        if isinstance(plan, ParseError) or len(plan.actions) != 1:
            raise IllegalAction("malformed", f"cannot read one pick_place action from {text!r}")
        return plan.actions[0]

    def is_goal(self, instance: Boxnet3dInstance, state: Any) -> bool:
        return all(z == DONE for _, z in state)

    def distance_to_goal(self, instance: Boxnet3dInstance, state: Any) -> float:
        p = problem_of(instance)
        total = 0
        for box, zone in state:
            path = p.box_path(box, zone)
            total += len(path) if path is not None else 100
        return float(total)

    def assemble(self, instance: Boxnet3dInstance, steps: list[list[Action]]) -> str:
        return "\n".join(a.text for step in steps for a in step)

    def describe_state(self, instance: Boxnet3dInstance, state: Any) -> str:
        p = problem_of(instance)
        return "; ".join(f"{b} in {p.bowl_of(b)} (done)" if z == DONE else f"{b} in {z}" for b, z in state)
