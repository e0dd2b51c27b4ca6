"""Shape Formation: one arm moves colour boxes onto grid points of target outlines, within a time limit.

A table holds colour boxes (axis-aligned square footprints of side `box_size`), bowls (disks)
and one target shape per colour: a circle, a polygon or a line. The arm's gripper starts at
`arm.home`, travels in straight lines at `arm.v_max` and spends `arm.handle_time` on each pick
and on each place. Answer: a JSON list of moves `{"box": "red_1", "place": [x, y]}` done in
order; each move travels from the gripper's position to the box, picks it, carries it to
`place` and puts it down there. The arm does not return home. Cost: the plan's total time.

Grid points. A shape whose colour has n boxes has a grid of points spread one even gap apart along
its outline: on a line the n points from end to end (gap length / (n - 1); one box: the middle);
on a circle or polygon (gap perimeter / n) `phases` phases, phase j's points at arc lengths
(j + 1/2) / phases x gap + i x gap from the outline's origin (a circle's point at angle 0 running
counter-clockwise, a polygon's first vertex running through the vertices in order). Every box
ends on a point of its shape, all boxes of a shape on one phase and each on its own point, so the
boxes are spread exactly evenly.

Canonical reading: a place within `on_shape_tolerance` of a grid point of its box's shape (the
nearest, if several) is read as that point before any rule runs; every rule and the time are
judged at the point, so how the coordinates are written (digits, exponent, an error inside the
tolerance) never changes legality or cost. A place farther from every grid point is `off_grid`.
Box names are read exactly as the instance spells them (any other spelling is `unknown_box`).

Rules, checked move by move in order, then on the final layout (first violation wins; `step` is
the 0-based index of the move, None for a box never moved). Each placement is judged against the
table at that moment: boxes already placed sit at their points, boxes not yet moved at their starts.
- `unknown_box`: a move names a box not in the instance.
- `box_moved_twice`: a move picks a box that an earlier move already placed.
- `off_grid`: the place is not within the tolerance of any grid point of the box's shape.
- `uneven_spacing`: the point is on another phase than an earlier box's on the same shape.
- `off_table`: the point's footprint is not entirely on the table.
- `on_bowl`: the point's footprint touches a bowl (its distance to the bowl's centre <= radius).
- `overlap`: the point's footprint interior meets another box's footprint (edges may touch);
  also two boxes on one point.
- `over_time`: the move ends after `t_max`.
- `off_shape`: after the last move, a box never moved is not on a grid point of its shape's phase
  (starts are drawn off every grid point, so every box has to be moved).
Parse failures: `malformed` (no JSON list of moves), `wrong_type` (a move that is not an object
with a string `box` and a `place` of two finite numbers), `duplicate_key` (an object repeating a key).

Scorings: nothing was published for this task, so `paper` applies exactly the `strict` rules.

Time limit: tiers with `t_max` use it; tiers with `t_factor` (tier 3 on) set t_max to the
reference's time times the factor, rounded up to 0.1 s, so T fits the reference with a margin
and a plan 25% slower than the reference misses it.

Reference solver (`csp.tasks.shape_formation.solver`, its search in `.exact`): A* over (boxes moved, points filled, gripper's
point), each shape's phase fixed by its first box, a point covering a waiting box's start filled
only after that box has left; the heuristic is the sum of two optimal assignments (each waiting
box carried to its own free point; each reached from its own source: the gripper's point or a
point still to be filled), which is admissible. It starts from the fast planner's plan
(`csp.tasks.shape_formation.plan`: per shape the legal phase of least Hungarian assignment cost, then a
nearest-ready tour improved by 2-opt and relocations) and runs to the end on up to 10 boxes
(tiers 1-3: optimal, `proven`); on larger instances it stops after a fixed number of expansions
and keeps the better plan, with the least f-value left open as the bound (never below the
closed-form bound: each box moved once at least its distance to its outline, home to the nearest
box, the least start-to-outline distance per later empty leg). Deterministic: the same on every
machine.

Modules: `models` (the data), `rules` (the grid points, the canonical reading and the validator
`examine`), `prompt` (the prompt text and the answer's reading), `generator`, `solver`, `stepwise`
(the step-wise interface); this one holds the task class.
"""

from __future__ import annotations

import math
import time

from csp.tasks.base import (
    Action,
    FamilyOffers,
    MysteryTask,
    ParseError,
    PublishedFigures,
    RankingHint,
    Reference,
    RejectedInstance,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.offers import Bench, Drawing, MutationHook
from csp.tasks.shape_formation import exact as shape_exact
from csp.tasks.shape_formation import stepwise
from csp.tasks.shape_formation.generator import generate_instance
from csp.tasks.shape_formation.models import (
    Move,
    ShapeFormationInstance,
    ShapeFormationLimits,
    ShapeFormationPlan,
    ShapeFormationTier,
)
from csp.tasks.shape_formation.prompt import format_moves, parse_moves, prompt_text
from csp.tasks.shape_formation.ranking import reference_order
from csp.tasks.shape_formation.rules import examine
from csp.tasks.shape_formation.solver import solve_reference
from csp.tasks.shape_formation.stepwise import StepState


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.shape_formation import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.shape_formation import mutations

    return mutations.canonical_mutations


def _bench() -> Bench:
    from csp.tasks.shape_formation import bench

    return bench


@register
class ShapeFormation(Task[ShapeFormationInstance, ShapeFormationPlan],
                     ReplayableTask[ShapeFormationInstance, ShapeFormationPlan], MysteryTask[ShapeFormationInstance]):
    """Shape Formation (defined by this project; nothing was published)."""

    name = "shape_formation"
    title = "Shape Formation"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, bench=_bench,
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=6, success_pct={
            "csp": 41.4, "only_question": 8.6, "code_answer": 11.4, "code_interpreter": 37.1,
            "saycan": 7.9, "hmas2": 12.9, "csp_no_complexity": 7.1, "csp_no_checker": 10.0}))
    instance_model = ShapeFormationInstance
    plan_model = ShapeFormationPlan
    tier_model = ShapeFormationTier
    limits_model = ShapeFormationLimits
    motion = True
    step_limit = 30

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> ShapeFormationInstance:
        return generate_instance(spec, tier, seed, instance_id)

    def symmetry_key(self, instance: ShapeFormationInstance) -> str:
        """Each shape's geometry with the starts of its boxes, and the bowls, all without names:
        colours, boxes and bowls are only names."""
        inst = instance
        shapes = sorted(repr((sh.model_dump(mode="json", exclude={"color"}),
                              sorted(b.position for b in inst.boxes.values() if b.color == sh.color)))
                        for sh in inst.shapes)
        bowls = sorted((b.center, b.radius) for b in inst.bowls.values())
        rest = inst.model_dump(mode="json", exclude={"id", "seed", "tier", "reference", "boxes", "bowls", "shapes"})
        return repr((shapes, bowls, sorted(rest.items())))

    def mystery_vocabulary(self, instance: ShapeFormationInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "bowl", "table", "gripper", "pick", "place", "placed", "move", "moved", "colour",
                "shape", "outline", "footprint", "circle", "line", "polygon", *sorted({b.color for b in instance.boxes.values()})]

    def prompt(self, instance: ShapeFormationInstance) -> str:
        return prompt_text(instance)

    def parse(self, text: str) -> ShapeFormationPlan | ParseError:
        try:
            return parse_moves(text)
        except Exception as exc:  # the parser must never raise on text
            return ParseError(code="malformed", message=f"unreadable answer: {type(exc).__name__}")

    def validate(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan,
                 scoring: Scoring = Scoring.STRICT) -> Verdict:
        # Nothing was published for this task: `paper` scoring is `strict`.
        return examine(instance, plan).verdict

    def solve(self, instance: ShapeFormationInstance, budget_s: float | None = None) -> Reference:
        """The exact planner within its deterministic time (the same result on every machine, so the
        wall budget is not used)."""
        began = time.perf_counter()
        found = solve_reference(instance)
        if found is None:
            raise RejectedInstance(f"{instance.id}: the reference planner finds no plan")
        # Places are the grid points exactly (the step-wise library offers the same points).
        plan = ShapeFormationPlan(moves=found.moves)
        cost = examine(instance, plan).verdict.metrics.get("cost", math.inf)
        # Proven: CP-SAT's bound lies within 4e-7 s of the optimum, under the 1e-6 s resolution of stored
        # costs, so the bound is stored as the cost; otherwise it is rounded down to that resolution.
        proven = found.proven and abs(cost - found.lower_bound) <= 1e-6
        bound = cost if proven else min(math.floor(found.lower_bound * 1e6) / 1e6, cost)
        return Reference(
            answer=self.format_answer(instance, plan), cost=cost, lower_bound=bound,
            bound_method=("A* over phase, assignment of boxes to grid points and move order, search exhausted "
                          "(admissible heuristic)" if proven else
                          f"the larger of the least f-value left open by A* after {shape_exact.EXPANSIONS} "
                          "expansions and: each box moved once (2 handling + distance to its outline / v_max), home "
                          "to the nearest box, the least start-to-outline distance per later empty leg"),
            proven=proven, solver=f"A* ({found.status}) from the phase+hungarian+2opt plan",
            seconds=round(found.seconds if found.seconds else time.perf_counter() - began, 4))

    def format_answer(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> str:
        return format_moves(plan)

    # -- incremental interface: actions place one box on one candidate slot (`stepwise`) ------------
    def initial_state(self, instance: ShapeFormationInstance) -> StepState:
        return stepwise.initial_state(instance)

    def legal_actions(self, instance: ShapeFormationInstance, state: StepState) -> list[Action]:
        return stepwise.legal_actions(instance, state)

    def apply_step(self, instance: ShapeFormationInstance, state: StepState, actions: list[Action]) -> StepState:
        return stepwise.apply_step(instance, state, actions)

    def is_goal(self, instance: ShapeFormationInstance, state: StepState) -> bool:
        # Every box on a distinct slot of its own shape fills each shape's even slots exactly.
        return len(state.placed) == len(instance.boxes)

    def distance_to_goal(self, instance: ShapeFormationInstance, state: StepState) -> float:
        """Seconds still needed at least: handling plus loaded travel to the nearest free slot."""
        return stepwise.distance_to_goal(instance, state)

    def assemble(self, instance: ShapeFormationInstance, steps: list[list[Action]]) -> str:
        moves = [Move(box=a.data["box"], place=tuple(a.data["place"])) for step in steps for a in step]
        return self.format_answer(instance, ShapeFormationPlan(moves=moves))

    def describe_state(self, instance: ShapeFormationInstance, state: StepState) -> str:
        return stepwise.describe_state(instance, state)

    def ranking_hint(self, instance: ShapeFormationInstance) -> RankingHint:
        return reference_order(self, instance)

    def plan_steps(self, instance: ShapeFormationInstance, plan: ShapeFormationPlan) -> list[list[Action]]:
        """One move per step, each place matched to the candidate slot at that point."""
        return stepwise.plan_steps(instance, plan)


# Re-exported: the names other packages import from this module.
__all__ = ["ShapeFormation", "ShapeFormationInstance", "ShapeFormationPlan"]
