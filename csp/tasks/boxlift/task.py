"""BoxLift: lift every box within a step budget, lifters combining on heavy boxes.

Validator codes (the first violated rule is reported):
- `malformed`: no `Step k:` line, or a step whose assignment list cannot be read;
- `unknown_weight`: an assignment names a weight that is no box of the instance;
- `box_not_remaining`: every box of that weight was already lifted;
- `bad_lifter_index`: a lifter index out of range or negative;
- `lifter_reused`: a lifter lifts twice in one step (also twice within one assignment);
- `over_capacity`: the assigned lifters' capacities sum below the box weight;
- `over_budget`: more steps than the step budget (strict only);
- `boxes_left`: some box is never lifted.

Canonical reading (strict), before any rule: steps are lines `Step k:` in any case, markdown
marks around the label allowed (`**Step 1:**`, `- Step 1:`); a step's list is a Python or JSON
literal, a trailing `,`, `;` or `.` after it ignored; a weight is an integer, an integral number
written as a float (`72.0`) read as that integer when the numeral is exactly it (`72.00000000000000001`
is not, though float rounds it to 72.0); lifter indices are integers. Rules compare
these integers.

`paper` is the released checker (csp.tasks.boxlift.paper), format included: steps split on
the case-sensitive word `Step`, only the first `step_budget` steps read, illegal assignments
skipped (the box stays, its lifters stay free), any unreadable step read fails the answer. Two
of its quirks are not reproduced, since they reward illegal answers: a negative lifter index
there wraps to a lifter from the end, and a lifter listed twice in one assignment counts twice;
both are skipped as illegal here. Nor is its `eval` (literal syntax only).
"""

from __future__ import annotations

import itertools
import random
from collections import Counter

from pydantic import ValidationError

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    MysteryTask,
    PaperReading,
    ParseError,
    PublishedFigures,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.boxlift import paper
from csp.tasks.boxlift.answer import format_assignments, format_steps, parse_step, read_plan
from csp.tasks.boxlift.cpsat import solve_boxlift
from csp.tasks.boxlift.greedy import greedy_estimate
from csp.tasks.boxlift.models import Assignment, BoxLiftInstance, BoxLiftPlan, BoxLiftTier
from csp.tasks.boxlift.rules import assignment_problem, validate_strict
from csp.tasks.offers import Bench, MutationHook, PublishedReader

_SOLVER = "boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)"


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _mutations() -> MutationHook:
    from csp.tasks.boxlift import mutations

    return mutations.canonical_mutations


def _published() -> PublishedReader:
    from csp.tasks.boxlift import published

    return published


def _bench() -> Bench:
    from csp.tasks.boxlift import bench

    return bench


@register
class BoxLift(Task[BoxLiftInstance, BoxLiftPlan], ReplayableTask[BoxLiftInstance, BoxLiftPlan],
              MysteryTask[BoxLiftInstance]):
    """Boxes of integer weight, lifters of integer capacity; fewest steps, within the greedy budget."""

    name = "boxlift"
    title = "BoxLift"
    offers = FamilyOffers(
        mutations=_mutations, published=_published, bench=_bench,
        # The texts the released evaluation hands its checker (csp/tasks/boxlift/README.md, `paper`).
        paper_reading=PaperReading(script="run_BoxLift_RoboSteer_test.py", judges_response=False, token_limit=2000, on_timeout="empty"),
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=3, success_pct={
            "csp": 17.6, "only_question": 6.4, "code_answer": 9.3, "code_interpreter": 19.6,
            "saycan": 6.8, "hmas2": 8.2, "csp_no_complexity": 14.3, "csp_no_checker": 13.2}))
    instance_model = BoxLiftInstance
    plan_model = BoxLiftPlan
    tier_model = BoxLiftTier
    multi_robot = True
    step_limit = 20

    # -- generate ---------------------------------------------------------------------------
    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> BoxLiftInstance:
        params = spec.tier_params(tier, BoxLiftTier)
        rng = random.Random(seed)
        boxes = [rng.randint(*params.weight) for _ in range(params.boxes)]
        lifters = [rng.randint(*params.capacity) for _ in range(params.lifters)]
        if max(boxes) > sum(lifters):
            raise RejectedInstance("a box is heavier than all lifters together")
        return BoxLiftInstance(
            task=self.name,
            id=instance_id,
            tier=tier,
            seed=seed,
            boxes=boxes,
            lifters=lifters,
            step_budget=greedy_estimate(boxes, lifters),
        )

    # -- prompt -----------------------------------------------------------------------------
    def symmetry_key(self, instance: BoxLiftInstance) -> str:
        """The multisets of weights and capacities: boxes and lifters are interchangeable but for them."""
        return repr((sorted(instance.boxes), sorted(instance.lifters), instance.step_budget))

    def mystery_vocabulary(self, instance: BoxLiftInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["BoxLift", "box", "lifter", "lift", "lifted", "weight", "capacity", "capacities", "carry"]

    def prompt(self, instance: BoxLiftInstance) -> str:
        return (
            "Task: BoxLift\n\n"
            f"Box weights: {instance.boxes}\n"
            f"Lifter capacities: {instance.lifters} (lifter i is the i-th entry, counting from 0)\n\n"
            "Lift every box in as few steps as you can, and in at most "
            f"{instance.step_budget} steps. The rules:\n"
            "1. In one step, any number of boxes may be lifted.\n"
            "2. In one step, each lifter works on at most one box.\n"
            "3. Several lifters may combine on one box; together their capacities must be at least "
            "its weight.\n"
            "4. Every box is lifted exactly once; name a box by its weight.\n\n"
            "Answer with one line per step, steps numbered from 1, each a list of "
            "(box weight, [lifter indices]) pairs:\n"
            "Step 1: [(weight, [i, j]), (weight, [k]), ...]\n"
            "Step 2: [...]\n\n"
            "Example, for boxes [50, 40, 30, 20, 20] and lifters [30, 25, 20, 40]:\n"
            "Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\n"
            "Step 2: [(30, [0]), (20, [1])]\n"
            "Here lifters 0 and 1 (30 + 25 = 55) carry the box of 50 together.\n\n"
            "Wrap the final answer in <<< and >>>, for example:\n"
            "<<<Step 1: [(50, [0, 1]), (40, [3]), (20, [2])]\nStep 2: [(30, [0]), (20, [1])]>>>\n"
        )

    # -- parse ------------------------------------------------------------------------------
    def parse(self, text: str) -> BoxLiftPlan | ParseError:
        return read_plan(text)

    # -- validate ---------------------------------------------------------------------------
    def validate(self, instance: BoxLiftInstance, plan: BoxLiftPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        if Scoring(scoring) is Scoring.PAPER:
            return paper.check(instance, f"<<<{self.format_answer(instance, plan)}>>>")
        return validate_strict(instance, plan)

    def check_paper(self, instance: BoxLiftInstance, text: str) -> Verdict:
        """The released checker on the raw response (csp.tasks.boxlift.paper)."""
        return paper.check(instance, text)

    # -- solve ------------------------------------------------------------------------------
    def solve(self, instance: BoxLiftInstance, budget_s: float | None = None) -> Reference:
        result = solve_boxlift(instance.boxes, instance.lifters, budget_s)
        return Reference(
            answer=format_steps(result.plan),
            cost=float(result.steps),
            lower_bound=float(result.lower_bound),
            bound_method=result.bound_method,
            proven=result.proven,
            solver=_SOLVER,
            seconds=round(result.seconds, 3),
        )

    def format_answer(self, instance: BoxLiftInstance, plan: BoxLiftPlan) -> str:
        lines = []
        for k, step in enumerate(plan.steps, start=1):
            if step.assignments is None:
                lines.append(f"Step {k}: {step.raw}")
            else:
                lines.append(f"Step {k}: " + format_assignments([(a.weight, a.lifters) for a in step.assignments]))
        return "\n".join(lines)

    # -- incremental interface --------------------------------------------------------------
    def initial_state(self, instance: BoxLiftInstance) -> tuple[int, ...]:
        """The state is the remaining box weights, heaviest first."""
        return tuple(sorted(instance.boxes, reverse=True))

    def legal_actions(self, instance: BoxLiftInstance, state: tuple[int, ...]) -> list[Action]:
        """Each remaining weight with each minimal lifter group that carries it (no lifter idle in it)."""
        caps = instance.lifters
        actions = []
        for w in sorted(set(state), reverse=True):
            for size in range(1, len(caps) + 1):
                for group in itertools.combinations(range(len(caps)), size):
                    total = sum(caps[j] for j in group)
                    if total >= w and all(total - caps[j] < w for j in group):
                        actions.append(_action(w, list(group)))
        return actions

    def apply_step(self, instance: BoxLiftInstance, state: tuple[int, ...], actions: list[Action]) -> tuple[int, ...]:
        remaining = Counter(state)
        used: set[int] = set()
        for act in actions:
            a = _assignment_of(act)
            problem = assignment_problem(instance, a, remaining, set(instance.boxes), used)
            if problem is not None:
                raise IllegalAction(*problem)
            remaining[a.weight] -= 1
            used.update(a.lifters)
        return tuple(sorted((w for w, n in remaining.items() for _ in range(n)), reverse=True))

    def is_goal(self, instance: BoxLiftInstance, state: tuple[int, ...]) -> bool:
        return not state

    def distance_to_goal(self, instance: BoxLiftInstance, state: tuple[int, ...]) -> float:
        """Remaining weight over total capacity: a fractional lower bound on the steps left."""
        return sum(state) / sum(instance.lifters)

    def assemble(self, instance: BoxLiftInstance, steps: list[list[Action]]) -> str:
        return format_steps([[(a.weight, a.lifters) for a in map(_assignment_of, step)] for step in steps])

    def describe_state(self, instance: BoxLiftInstance, state: tuple[int, ...]) -> str:
        return f"Remaining boxes: {list(state)}; lifter capacities: {instance.lifters}"

    def plan_steps(self, instance: BoxLiftInstance, plan: BoxLiftPlan) -> list[list[Action]]:
        """Each step's assignments, every group cut to a minimal sub-group (the form `legal_actions` offers)."""
        caps = instance.lifters
        steps = []
        for step in plan.steps:
            actions = []
            for a in step.assignments or []:
                group = [j for j in a.lifters if 0 <= j < len(caps)]
                for j in sorted(group, key=lambda j: caps[j]):  # drop the weakest spare lifters first
                    if sum(caps[i] for i in group) - caps[j] >= a.weight:
                        group.remove(j)
                actions.append(_action(a.weight, sorted(group)))
            steps.append(actions)
        return steps


def _action(weight: int, lifters: list[int]) -> Action:
    return Action(
        text=f"({weight}, {lifters})",
        robot="lifters " + ",".join(map(str, lifters)),
        data={"weight": weight, "lifters": lifters},
    )


def _assignment_of(action: Action) -> Assignment:
    """An Action's assignment: from its data, else parsed from its text."""
    if isinstance(action.data, dict):
        try:
            return Assignment.model_validate(action.data)
        except ValidationError as exc:
            raise IllegalAction("malformed", f"action {action.text!r} has unreadable data") from exc
    step = parse_step(action.text)
    if not step.assignments or len(step.assignments) != 1:
        raise IllegalAction("malformed", f"action {action.text!r} is not one (weight, [lifters]) pair")
    return step.assignments[0]
