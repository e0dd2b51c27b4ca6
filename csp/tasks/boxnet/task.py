"""BoxNet: arms on a grid of unit squares push colour boxes to adjacent squares and into same-colour targets.

Grid of rows x cols unit squares; square (r, c) (0-based row r, column c) has centre
`[r + 0.5, c + 0.5]` and one arm `Agent[r + 0.5, c + 0.5]`. Each colour (blue, red, green) has
one box and one target. An arm acts only on a box in its own square: `move(box_red, square[x, y])`
pushes it to a 4-neighbour square, `move(box_red, target_red)` puts it into the same-colour target
in its square, which removes box and target. Answer: a JSON list of steps, each an object
`"Agent[x, y]" -> action`; an arm appears only when it acts. Cost: steps (makespan); `actions`
is reported too.

Validator codes (strict), checked per step and action in listed order (`step` is 0-based):
- `bad_agent`: a key is not of the form `Agent[x, y]`.
- `agent_off_grid`: a key names no square centre of the grid.
- `duplicate_agent`: an arm appears twice in one step (duplicate JSON keys are detected).
- `bad_action`: a value is not of the form `move(box_<colour>, destination)`.
- `unknown_box`: the moved object is not a box of this instance (e.g. a target or `box_yellow`).
- `box_moved_twice`: a box already moved by another arm in the same step.
- `box_gone`: the box was put into its target in an earlier step.
- `box_not_in_square`: the box is not in the arm's square at the start of the step.
- `destination_off_grid`: a destination square lies outside the grid.
- `not_adjacent`: a destination square is not a 4-neighbour of the arm's square.
- `wrong_target`: the destination is a target of another colour (or no colour of this instance).
- `target_not_here`: the same-colour target is not in the arm's square.
- `boxes_left`: after the last step some box is not in its target.
Parse failures (no JSON list, a step that is not an object, a key or action that is not a
string) are `malformed`.

Canonical reading (strict), before any rule: the answer is the first list of objects in the
answer span (JSON or a Python literal, repeated keys kept so that they can be refused); keys and
actions are read NFKC-normalised and in any case (`agent[0.5,1.5]`, `Move(Box_Red, Target_Red)`);
coordinates are decimal numbers read from their digits, so `0.50` is `0.5` but
`0.50000000000000001` (which float rounds to 0.5) is no centre; spaces are free. Every rule compares squares
(integer row, column) and colour names, so two spellings of one arm in a step are
`duplicate_agent`.

Scorings: `strict` judges all actions of a step against the state at the start of the step.
`paper` is the released checker (csp.tasks.boxnet.paper), format included: `json.loads` of
the last `<<<...>>>` span (duplicate keys keep the last value), `move(<item>, <destination>)`
with a space after the comma, actions applied one after another to the live state (a box pushed
into a square may be pushed again by that square's arm in the same step), illegal actions
skipped, any item pushable, targets included. Success: no item left. Answers on which the
released code raises fail as `published_crash`.

Reference solver: csp.tasks.boxnet.search (lexicographic A*: fewest steps, then fewest actions).
"""

from __future__ import annotations

import json
import random
import time

from csp.tasks.base import (
    Action,
    FamilyOffers,
    IllegalAction,
    MysteryTask,
    PaperReading,
    ParseError,
    PublishedFigures,
    Reference,
    ReplayableTask,
    Scoring,
    Task,
    TaskSpec,
    Verdict,
    register,
)
from csp.tasks.boxnet import paper
from csp.tasks.boxnet.answer import read_steps
from csp.tasks.boxnet.models import (
    COLOURS,
    BoxnetInstance,
    BoxnetPlan,
    BoxnetTier,
    Square,
    agent_name,
    centre_text,
    square_of,
)
from csp.tasks.boxnet.rules import State, action_text, strict_action, validate_strict
from csp.tasks.boxnet.search import GridProblem, solve_boxnet
from csp.tasks.offers import Drawing, MutationHook, PublishedReader


def grid_problem(instance: BoxnetInstance) -> GridProblem:
    """The solver's view: grid size and per colour the box and target squares."""
    colours = [c for c in COLOURS if c in instance.boxes]
    return GridProblem(
        rows=instance.rows,
        cols=instance.cols,
        colours=tuple(colours),
        boxes=tuple(_square(instance, instance.boxes[c]) for c in colours),
        targets=tuple(_square(instance, instance.targets[c]) for c in colours),
    )


def _square(instance: BoxnetInstance, centre: tuple[float, float]) -> Square:
    """`square_of` for a centre the instance's validation already placed on the grid."""
    square = square_of(instance, centre)
    if square is None:
        raise ValueError(f"{list(centre)} is not a square centre of the {instance.rows}x{instance.cols} grid")
    return square


# The family's optional modules import this one, so `offers` names them by loaders that import on first use.
def _drawing() -> Drawing:
    from csp.tasks.boxnet import drawing

    return drawing


def _mutations() -> MutationHook:
    from csp.tasks.boxnet import mutations

    return mutations.canonical_mutations


def _published() -> PublishedReader:
    from csp.tasks.boxnet import published

    return published


@register
class Boxnet(Task[BoxnetInstance, BoxnetPlan], ReplayableTask[BoxnetInstance, BoxnetPlan],
             MysteryTask[BoxnetInstance]):
    """BoxNet on a grid of unit squares, answers as JSON lists of per-step agent actions."""

    name = "boxnet"
    title = "BoxNet"
    offers = FamilyOffers(
        drawing=_drawing, mutations=_mutations, published=_published,
        # The texts the released evaluation hands its checker (csp/tasks/boxnet/README.md, `paper`).
        paper_reading=PaperReading(script="run_BoxNet1_RoboSteer_test.py", judges_response=True, token_limit=2000, on_timeout="response"),
        # Table I of the paper (GPT-4o), this family's row.
        published_figures=PublishedFigures(row=1, success_pct={
            "csp": 74.2, "only_question": 27.5, "code_answer": 68.3, "code_interpreter": 76.7,
            "saycan": 42.9, "hmas2": 50.7, "csp_no_complexity": 70.0, "csp_no_checker": 71.4}))
    instance_model = BoxnetInstance
    plan_model = BoxnetPlan
    tier_model = BoxnetTier
    multi_robot = True
    step_limit = 40

    def generate(self, spec: TaskSpec, tier: int, seed: int, instance_id: str) -> BoxnetInstance:
        params = spec.tier_params(tier, BoxnetTier)
        rows, cols = params.rows, params.cols
        rng = random.Random(seed)

        def draw() -> tuple[float, float]:
            return rng.randrange(rows) + 0.5, rng.randrange(cols) + 0.5

        boxes = {c: draw() for c in COLOURS}
        targets = {c: draw() for c in COLOURS}
        return BoxnetInstance(task=self.name, id=instance_id, tier=tier, seed=seed, rows=rows, cols=cols,
                              boxes=boxes, targets=targets)

    def symmetry_key(self, instance: BoxnetInstance) -> str:
        """The grid and the (box, target) square pairs without their colours: colours are only names."""
        pairs = sorted((tuple(instance.boxes[c]), tuple(instance.targets[c])) for c in instance.boxes)
        return repr((instance.rows, instance.cols, pairs))

    def mystery_vocabulary(self, instance: BoxnetInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "target", "square", "Agent", "move", "moved", "push", "put", "colour", *instance.boxes]

    def prompt(self, instance: BoxnetInstance) -> str:
        state = self.initial_state(instance)
        example = self.legal_actions(instance, state)[0]
        lines = [
            f"You direct robot arms on a grid of {instance.rows} x {instance.cols} unit squares. A square is named by "
            "its centre: square[x, y], where x = row + 0.5 and y = column + 0.5 (rows and columns counted from 0). "
            "Every square holds one arm, named Agent[x, y] after its square.",
            "Each colour has one box and one target. Goal: put every box into the target of its colour.",
            "Rules:",
            "1. An arm handles only boxes in its own square. It may push one box to a neighbouring square "
            "(x or y differs by exactly 1), written move(box_<colour>, square[x, y]), or put it into the "
            "same-colour target in its own square, written move(box_<colour>, target_<colour>); the box and "
            "the target then disappear.",
            "2. In one step every arm does at most one action, and each box is moved by at most one arm. "
            "All actions of a step are judged against the positions at the start of that step.",
            "3. A square may hold several boxes and targets. Use as few steps as possible.",
            "",
            "Current squares and what each arm can do:",
        ]
        for r in range(instance.rows):
            for c in range(instance.cols):
                items = [f"box_{k}" for k in COLOURS if k in instance.boxes and square_of(instance, instance.boxes[k]) == (r, c)]
                items += [f"target_{k}" for k in COLOURS if k in instance.targets and square_of(instance, instance.targets[k]) == (r, c)]
                can = [a.text for a in self.legal_actions(instance, state) if a.robot == agent_name((r, c))]
                lines.append(f"- {agent_name((r, c))} in square{centre_text((r, c))}: sees {items or 'nothing'}; can do {can or 'nothing'}")
        lines += [
            "",
            "Answer with a JSON list of steps. Each step is an object mapping an agent name to its action; "
            "list an agent only in steps where it acts. For example, a first step in which only one arm acts is",
            f"[{json.dumps({example.robot: example.text})}]",
            "(your answer continues with further steps until every box is in its target).",
            "Surround the final answer (the whole list) with <<< and >>>.",
        ]
        return "\n".join(lines)

    def parse(self, text: str) -> BoxnetPlan | ParseError:
        steps = read_steps(text, "steps (objects mapping 'Agent[x, y]' to an action)")
        return steps if isinstance(steps, ParseError) else BoxnetPlan(steps=steps)

    def validate(self, instance: BoxnetInstance, plan: BoxnetPlan, scoring: Scoring = Scoring.STRICT) -> Verdict:
        if Scoring(scoring) is Scoring.PAPER:
            return paper.check(instance, f"<<<{self.format_answer(instance, plan)}>>>")
        return validate_strict(instance, plan)

    def check_paper(self, instance: BoxnetInstance, text: str) -> Verdict:
        """The released checker on the raw response (csp.tasks.boxnet.paper)."""
        return paper.check(instance, text)

    def solve(self, instance: BoxnetInstance, budget_s: float | None = None) -> Reference:
        start = time.perf_counter()
        result = solve_boxnet(grid_problem(instance), budget_s)
        colours = [c for c in COLOURS if c in instance.boxes]
        plan = BoxnetPlan(steps=[
            [(agent_name(arm), action_text(colours[k], dest)) for k, arm, dest in step] for step in result.steps
        ])
        return Reference(answer=self.format_answer(instance, plan), cost=len(result.steps), lower_bound=result.lower_bound,
                         bound_method=result.bound_method, proven=result.proven, solver=result.solver,
                         seconds=round(time.perf_counter() - start, 4))

    def format_answer(self, instance: BoxnetInstance, plan: BoxnetPlan) -> str:
        # Built by hand so duplicate keys (which a dict would merge) survive a round trip.
        steps = ["{" + ", ".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in step) + "}" for step in plan.steps]
        return "[" + ", ".join(steps) + "]"

    # -- incremental interface -----------------------------------------------------------
    def initial_state(self, instance: BoxnetInstance) -> State:
        return tuple(square_of(instance, instance.boxes[c]) for c in COLOURS if c in instance.boxes)

    def legal_actions(self, instance: BoxnetInstance, state: State) -> list[Action]:
        colours = [c for c in COLOURS if c in instance.boxes]
        out: list[Action] = []
        for colour, where in zip(colours, state, strict=True):
            if where is None:
                continue
            r, c = where
            for dest in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
                if 0 <= dest[0] < instance.rows and 0 <= dest[1] < instance.cols:
                    out.append(Action(text=action_text(colour, dest), robot=agent_name(where), data=(colour, dest)))
            if square_of(instance, instance.targets[colour]) == where:
                out.append(Action(text=action_text(colour, None), robot=agent_name(where), data=(colour, None)))
        return sorted(out, key=lambda a: (a.robot, a.text))

    def apply_step(self, instance: BoxnetInstance, state: State, actions: list[Action]) -> State:
        colours = [c for c in COLOURS if c in instance.boxes]
        seen: set[Square] = set()
        moved: dict[str, Square] = {}
        new = list(state)
        for action in actions:
            checked = strict_action(instance, colours, state, action.robot, action.text, seen, moved, 0)
            if isinstance(checked, Verdict):
                raise IllegalAction(checked.code, checked.message.removeprefix("step 0: "))
            new[colours.index(checked[0])] = checked[1]
        return tuple(new)

    def is_goal(self, instance: BoxnetInstance, state: State) -> bool:
        return all(where is None for where in state)

    def distance_to_goal(self, instance: BoxnetInstance, state: State) -> float:
        problem = grid_problem(instance)
        return float(sum(problem.distance(k, where) for k, where in enumerate(state)))

    def assemble(self, instance: BoxnetInstance, steps: list[list[Action]]) -> str:
        return self.format_answer(instance, BoxnetPlan(steps=[[(a.robot, a.text) for a in step] for step in steps]))

    def describe_state(self, instance: BoxnetInstance, state: State) -> str:
        colours = [c for c in COLOURS if c in instance.boxes]
        parts = [f"box_{c} in square{centre_text(w)}" if w else f"box_{c} done" for c, w in zip(colours, state, strict=True)]
        return "; ".join(parts)

    def plan_steps(self, instance: BoxnetInstance, plan: BoxnetPlan) -> list[list[Action]]:
        """Each answer step as its (agent, action) pairs."""
        return [[Action(text=text, robot=agent) for agent, text in step] for step in plan.steps]
