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
"""

from __future__ import annotations

import random
import re
import time
from dataclasses import dataclass, field
from typing import Any, ClassVar, Literal

import networkx as nx
from pydantic import BaseModel, ConfigDict, Field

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
    PlanRequest,
    Reference,
    RejectedInstance,
    Scoring,
    StepwiseTask,
    Task,
    TaskSpec,
    TrialRecord,
    Verdict,
    register,
)
from csp.tasks.boxnet3d.sim import layout
from csp.tasks.offers import Bench, Drawing, MutationHook
from csp.tasks.parsing import DuplicateKey, canonical_text, extract_answer, first_json_value

DONE = "done"  # zone marker of a box inside its own bowl
OFF = "outside"  # zone marker of a box that lies in no zone (off the band, or unseen)


class Boxnet3dTier(BaseModel):
    """One tier of the spec: how many arms and boxes."""

    model_config = ConfigDict(extra="forbid")

    arms: int = Field(ge=2)
    boxes: int = Field(ge=1)


class Boxnet3dLimits(BaseModel):
    """The spec's limits: border capacity for the generator, slip chance and action limit for the bench."""

    model_config = ConfigDict(extra="forbid")

    border_capacity: int = 4
    slip_prob: float = 0.1
    max_steps: int = 60


class TableArm(BaseModel):
    """One arm: base position on the table and the zones it can reach."""

    model_config = ConfigDict(extra="forbid")
    base: list[float]
    reach: list[str]


class ZoneSpec(BaseModel):
    """A workspace region or a border zone: an axis-aligned rectangle [xmin, ymin, xmax, ymax]."""

    model_config = ConfigDict(extra="forbid")
    kind: Literal["region", "border"]
    rect: list[float]


class TableBox(BaseModel):
    """A coloured box lying on the table."""

    model_config = ConfigDict(extra="forbid")
    color: str
    position: list[float] = Field(description="[x, y] of the box centre on the table")


class TableBowl(BaseModel):
    """A bowl on the table that takes the boxes of its colour."""

    model_config = ConfigDict(extra="forbid")
    color: str
    center: list[float]
    radius: float


class Boxnet3dInstance(Instance):
    """A seeded scene: arms in a row, their zones, colour boxes and same-colour bowls."""

    task: str = "boxnet3d"
    arms: dict[str, TableArm]
    zones: dict[str, ZoneSpec]
    boxes: dict[str, TableBox]
    bowls: dict[str, TableBowl]
    box_size: float
    border_capacity: int


class PickPlace(BaseModel):
    model_config = ConfigDict(extra="forbid")
    arm: str
    box: str
    destination: str

    def text(self) -> str:
        return f"pick_place({self.arm}, {self.box}, {self.destination})"


class Boxnet3dPlan(Plan):
    actions: list[PickPlace]


# -- the symbolic problem ----------------------------------------------------------------------
@dataclass
class RegionProblem:
    """The region graph and a box placement; built from an instance or from prompt text."""

    reach: dict[str, list[str]]  # arm -> zones
    zone_kind: dict[str, str]  # zone -> region | border
    bowl_zone: dict[str, str]  # bowl -> zone it stands in
    bowl_color: dict[str, str]
    box_color: dict[str, str]
    start: dict[str, str]  # box -> zone, DONE or OFF
    capacity: int
    _graph: Any = field(default=None, repr=False)

    def bowl_of(self, box: str) -> str | None:
        return next((b for b, c in self.bowl_color.items() if c == self.box_color[box]), None)

    def graph(self) -> nx.DiGraph:
        """Zones and bowls as nodes; an edge when one arm reaches both ends (labelled by that arm)."""
        if self._graph is None:
            g = nx.DiGraph()
            for arm in sorted(self.reach):
                zs = self.reach[arm]
                targets = [z for z in zs if self.zone_kind.get(z) == "border"]
                targets += [b for b in sorted(self.bowl_zone) if self.bowl_zone[b] in zs]
                for z in zs:
                    for t in targets:
                        if t != z and not g.has_edge(z, t):
                            g.add_edge(z, t, arm=arm)
            self._graph = g
        return self._graph

    def box_path(self, box: str, zone: str) -> list[tuple[str, str]] | None:
        """Fewest (arm, destination) moves taking `box` from `zone` to its bowl, or None."""
        bowl = self.bowl_of(box)
        g = self.graph()
        if zone == DONE:
            return []
        if bowl is None or zone == OFF or zone not in g or bowl not in g:
            return None
        try:
            nodes = nx.shortest_path(g, zone, bowl)
        except nx.NetworkXNoPath:
            return None
        return [(g.edges[a, b]["arm"], b) for a, b in zip(nodes, nodes[1:], strict=False)]


def box_zone(instance: Boxnet3dInstance, name: str) -> str:
    """DONE if the box's centre lies inside its own bowl, else the zone under it, else OFF."""
    box = instance.boxes[name]
    for bowl in instance.bowls.values():
        if bowl.color == box.color:
            dx, dy = box.position[0] - bowl.center[0], box.position[1] - bowl.center[1]
            if dx * dx + dy * dy <= bowl.radius**2:
                return DONE
    rects = {z: spec.rect for z, spec in instance.zones.items()}
    return layout.zone_at(rects, box.position) or OFF


def problem_of(instance: Boxnet3dInstance) -> RegionProblem:
    rects = {z: spec.rect for z, spec in instance.zones.items()}
    return RegionProblem(
        reach={a: list(s.reach) for a, s in instance.arms.items()},
        zone_kind={z: s.kind for z, s in instance.zones.items()},
        bowl_zone={b: layout.zone_at(rects, s.center) or OFF for b, s in instance.bowls.items()},
        bowl_color={b: s.color for b, s in instance.bowls.items()},
        box_color={b: s.color for b, s in instance.boxes.items()},
        start={b: box_zone(instance, b) for b in instance.boxes},
        capacity=instance.border_capacity,
    )


def check_action(p: RegionProblem, state: dict[str, str], act: PickPlace) -> tuple[str, str] | None:
    """The (code, reason) that makes `act` illegal in `state`, or None when it is legal."""
    if act.arm not in p.reach:
        return "unknown_arm", f"there is no arm {act.arm!r}"
    if act.box not in p.box_color:
        return "unknown_box", f"there is no box {act.box!r}"
    dest = act.destination
    if dest not in p.bowl_zone and p.zone_kind.get(dest) != "border":
        if p.zone_kind.get(dest) == "region":
            return "not_a_destination", f"{dest} is a workspace region; a box goes into a bowl or onto a border zone"
        return "unknown_destination", f"there is no bowl or border zone {dest!r}"
    zone = state[act.box]
    if zone == DONE:
        return "box_already_in_bowl", f"{act.box} is already in its bowl"
    if zone == OFF:
        return "box_unreachable", f"{act.box} lies outside every zone, where no arm reaches"
    reach = p.reach[act.arm]
    if zone not in reach:
        return "box_out_of_reach", f"{act.arm} cannot pick {act.box}: it lies in {zone}, outside {act.arm}'s reach ({', '.join(reach)})"
    if dest in p.bowl_zone:
        if p.bowl_color[dest] != p.box_color[act.box]:
            return "wrong_bowl", f"{act.box} is {p.box_color[act.box]} but {dest} is {p.bowl_color[dest]}"
        if p.bowl_zone[dest] not in reach:
            return "destination_out_of_reach", f"{act.arm} cannot place into {dest}: it stands in {p.bowl_zone[dest]}, outside {act.arm}'s reach ({', '.join(reach)})"
        return None
    if dest not in reach:
        return "destination_out_of_reach", f"{act.arm} cannot place onto {dest}: outside {act.arm}'s reach ({', '.join(reach)})"
    if dest == zone:
        return "no_move", f"{act.box} already lies in {dest}"
    if sum(1 for z in state.values() if z == dest) >= p.capacity:
        return "border_full", f"{dest} already holds {p.capacity} boxes"
    return None


def apply_action(p: RegionProblem, state: dict[str, str], act: PickPlace) -> dict[str, str]:
    """The placement after a legal action."""
    new = dict(state)
    new[act.box] = DONE if act.destination in p.bowl_zone else act.destination
    return new


def validate_problem(p: RegionProblem, actions: list[PickPlace], scoring: Scoring = Scoring.STRICT) -> Verdict:
    """Judge a sequence of actions from the problem's start placement."""
    state = dict(p.start)
    applied = 0
    for i, act in enumerate(actions):
        err = check_action(p, state, act)
        if err is not None:
            if scoring == Scoring.STRICT:
                return Verdict.fail(err[0], f"step {i}: {act.text()}: {err[1]}", step=i,
                                    robot=act.arm if act.arm in p.reach else None)
            continue
        state = apply_action(p, state, act)
        applied += 1
    left = sorted(b for b, z in state.items() if z != DONE)
    if left:
        where = ", ".join(f"{b} in {state[b]}" for b in left)
        return Verdict.fail("goal_not_reached", f"after the plan {len(left)} box(es) are not in their bowls: {where}")
    return Verdict.ok(cost=float(len(actions) if scoring == Scoring.STRICT else applied))


def reference_actions(p: RegionProblem) -> tuple[list[PickPlace], int]:
    """Per-box shortest paths, boxes on borders first (frees slots); returns actions and lower bound."""
    paths: dict[str, list[tuple[str, str]]] = {}
    for box in sorted(p.start):
        path = p.box_path(box, p.start[box])
        if path is None:
            where = "outside every zone" if p.start[box] == OFF else f"in {p.start[box]}"
            raise ValueError(f"unsolvable: {box} lies {where} and no arm chain reaches its bowl")
        paths[box] = path
    order = sorted(paths, key=lambda b: (p.zone_kind.get(p.start[b]) != "border", b))
    actions = [PickPlace(arm=arm, box=b, destination=dest) for b in order for arm, dest in paths[b]]
    return actions, sum(len(v) for v in paths.values())


def format_actions(actions: list[PickPlace]) -> str:
    return "\n".join(a.text() for a in actions)


# -- prompt text, and reading a problem back from it (for oracles and re-planning) ------------------
def describe_scene(instance: Boxnet3dInstance) -> str:
    """The state text: arms and their reach, bowls, and where every box lies."""
    p = problem_of(instance)
    lines = ["Arms and the zones each can reach:"]
    lines += [f"- {a} reaches: {', '.join(s.reach)}" for a, s in instance.arms.items()]
    lines.append(f"Each border zone holds at most {instance.border_capacity} boxes at a time.")
    lines.append("Bowls:")
    for b, bowl in instance.bowls.items():
        lines.append(f"- {b} ({bowl.color}) in {p.bowl_zone[b]} at ({bowl.center[0]:.3f}, {bowl.center[1]:.3f})")
    lines.append("Boxes:")
    for b, box in instance.boxes.items():
        zone = p.start[b]
        where = f"in {p.bowl_of(b)} (done)" if zone == DONE else ("outside every zone" if zone == OFF else f"in {zone}")
        lines.append(f"- {b} ({box.color}) {where} at ({box.position[0]:.3f}, {box.position[1]:.3f})")
    return "\n".join(lines)


_ARM_LINE = re.compile(r"^- (\S+) reaches: (.+)$", re.M)
_CAP_LINE = re.compile(r"holds at most (\d+) boxes")
_BOWL_LINE = re.compile(r"^- (bowl_\S+) \((\w+)\) in (\S+) at", re.M)
_BOX_LINE = re.compile(r"^- (box_\S+) \((\w+)\) (in (\S+)( \(done\))?|outside every zone) at", re.M)


def problem_from_text(text: str) -> RegionProblem:
    """Read the region graph and box placement back from a prompt (raises ValueError if absent)."""
    reach = {m[1]: [z.strip() for z in m[2].split(",")] for m in _ARM_LINE.finditer(text)}
    cap = _CAP_LINE.search(text)
    if not reach or cap is None:
        raise ValueError("the text holds no BoxNet-3D scene description")
    zone_kind = {z: ("border" if z.startswith("border") else "region") for zs in reach.values() for z in zs}
    bowls = {m[1]: (m[2], m[3]) for m in _BOWL_LINE.finditer(text)}
    start: dict[str, str] = {}
    color: dict[str, str] = {}
    for m in _BOX_LINE.finditer(text):
        color[m[1]] = m[2]
        start[m[1]] = OFF if m[3] == "outside every zone" else (DONE if m[5] else m[4])
    return RegionProblem(reach=reach, zone_kind=zone_kind, bowl_zone={b: v[1] for b, v in bowls.items()},
                   bowl_color={b: v[0] for b, v in bowls.items()}, box_color=color, start=start,
                   capacity=int(cap[1]))


def solve_text(prompt_text: str) -> str:
    """The reference answer for any BoxNet-3D prompt (also a re-planning prompt), wrapped in <<< >>>."""
    actions, _ = reference_actions(problem_from_text(prompt_text))
    return f"<<<\n{format_actions(actions)}\n>>>"


def solve_request(request: PlanRequest) -> str:
    """The reference planner of a closed loop: the reference answer for the prompt of the scene it hands over."""
    return solve_text(request.prompt)


PROMPT_HEAD = """Robot arms stand in a row behind a table. Each arm can pick and place only inside its own \
workspace region and on the border zones it shares with its neighbours. Colour boxes lie on the \
table; each must end in the bowl of its own colour."""

PROMPT_RULES = """Action: pick_place(arm, box, destination). The arm picks the box from the zone where it \
lies and puts it into a bowl or onto a border zone; the arm must reach both the box's zone and the \
destination (a bowl counts as being in the zone it stands in). A box put into the bowl of its \
colour is finished and stays there. A workspace region is never a destination. Actions run one \
after another, in the order given.
Goal: every box in its bowl, with as few actions as possible.
Answer format: one action per line. For example, if box_red lay in region_1 and bowl_red stood in \
region_2, this would be a complete answer for that box:
pick_place(arm_1, box_red, border_1_2)
pick_place(arm_2, box_red, bowl_red)
Wrap the final answer in <<< and >>>."""


_CALL = re.compile(r"pick_place\s*\(\s*([^,()]+?)\s*,\s*([^,()]+?)\s*,\s*([^,()]+?)\s*\)")


def _is_action_list(value: Any) -> bool:
    """Whether a JSON value has the shape of an answer: a list of actions, or an object holding one."""
    if isinstance(value, dict):
        value = value.get("actions", value.get("plan"))
    return isinstance(value, list) and all(isinstance(item, dict | list | tuple) for item in value)


def _name(value: Any) -> str:
    """A name as the rules compare it: NFKC-normalised, unquoted, lower case (every instance name is)."""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"expected a name, got {value!r}")
    return canonical_text(value).strip().strip("'\"").strip().lower()


class TrialOptions(BaseModel):
    """A closed-loop trial's settings (the run config's `task.trial`): perception, slips and limits."""

    model_config = ConfigDict(extra="forbid")

    perception: Literal["state", "camera"] = Field(default="state", description="how the scene is observed")
    slip_prob: float = Field(default=0.1, ge=0, le=1, description="chance that an executed action slips")
    max_steps: int = Field(default=60, ge=1, description="executed actions before the trial stops")
    max_plans: int | None = Field(default=None, ge=1, description="planner calls; default max_steps")
    seed: int | None = Field(default=None, description="the slips' random seed; default the instance's")
    forced_slips: tuple[int, ...] = Field(default=(), description="indices of actions that always slip")
    frames_dir: str | None = Field(default=None, description="where to write rendered frames, if anywhere")
    frame_every: int = Field(default=24, ge=1, description="simulation steps between frames")
    gui: bool = False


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
        params, limits = spec.tier_params(tier, Boxnet3dTier), spec.limits_as(Boxnet3dLimits)
        n_arms, n_boxes = params.arms, params.boxes
        if not 2 <= n_arms or not 1 <= n_boxes <= len(layout.COLORS):
            raise ValueError(f"boxnet3d tier {tier}: need arms >= 2 and 1..{len(layout.COLORS)} boxes")
        rng = random.Random(seed)
        all_zones = layout.zones(n_arms)
        regions = [z for z, s in all_zones.items() if s["kind"] == "region"]
        drawn = set(rng.sample(list(layout.COLORS), n_boxes))
        colors = [c for c in layout.COLORS if c in drawn]
        bowls: dict[str, TableBowl] = {}
        margin = layout.BOWL_RADIUS + 0.01
        for c in colors:
            for _ in range(200):
                r = all_zones[rng.choice(regions)]["rect"]
                xy = [round(rng.uniform(r[0] + margin, r[2] - margin), 3),
                      round(rng.uniform(layout.PLACE_Y[0] + margin, layout.PLACE_Y[1] - margin), 3)]
                if all(_dist(xy, b.center) >= 2 * layout.BOWL_RADIUS + 0.03 for b in bowls.values()):
                    bowls[f"bowl_{c}"] = TableBowl(color=c, center=xy, radius=layout.BOWL_RADIUS)
                    break
            else:
                raise RejectedInstance("no room for the bowls")
        boxes: dict[str, TableBox] = {}
        used_slots: set[tuple[float, float]] = set()
        half = layout.BOX_SIZE / 2 + 0.01
        for c in colors:
            for _ in range(200):
                zname = rng.choice(list(all_zones))
                r = all_zones[zname]["rect"]
                if all_zones[zname]["kind"] == "border":
                    free = [s for s in layout.border_slots(r) if s not in used_slots]
                    if len(layout.border_slots(r)) - len(free) >= limits.border_capacity - 2:
                        continue
                    slot = rng.choice(free)
                    xy = [round(slot[0] + rng.uniform(-0.01, 0.01), 3), round(slot[1], 3)]
                else:
                    slot = None
                    xy = [round(rng.uniform(r[0] + half, r[2] - half), 3),
                          round(rng.uniform(layout.PLACE_Y[0] + half, layout.PLACE_Y[1] - half), 3)]
                if any(_dist(xy, b.position) < 0.09 for b in boxes.values()):
                    continue
                if any(_dist(xy, b.center) < layout.BOWL_RADIUS + 0.045 for b in bowls.values()):
                    continue
                if slot is not None:
                    used_slots.add(slot)
                boxes[f"box_{c}"] = TableBox(color=c, position=xy)
                break
            else:
                raise RejectedInstance("no room for the boxes")
        arms = {a: TableArm(base=base, reach=[z for z, s in all_zones.items() if a in s["arms"]])
                for a, base in layout.arm_bases(n_arms).items()}
        return Boxnet3dInstance(
            id=instance_id, tier=tier, seed=seed, arms=arms,
            zones={z: ZoneSpec(kind=s["kind"], rect=s["rect"]) for z, s in all_zones.items()},
            boxes=boxes, bowls=bowls, box_size=layout.BOX_SIZE,
            border_capacity=limits.border_capacity,
        )

    # -- question and answer ---------------------------------------------------------------------
    def mystery_vocabulary(self, instance: Boxnet3dInstance) -> list[str]:
        """Words the mystery variant renames (kinds, names, actions and predicates of the prompt)."""
        return ["robot", "arm", "box", "bowl", "table", "region", "border", "zone", "workspace", "pick", "place", "put",
                "colour", *sorted({b.color for b in instance.boxes.values()})]

    def prompt(self, instance: Boxnet3dInstance) -> str:
        return f"{PROMPT_HEAD}\n\n{describe_scene(instance)}\n\n{PROMPT_RULES}"

    def parse(self, text: str) -> Boxnet3dPlan | ParseError:
        try:
            body = extract_answer(text)
            calls = _CALL.findall(body)
            if calls:
                return Boxnet3dPlan(actions=[PickPlace(arm=_name(a), box=_name(b), destination=_name(d)) for a, b, d in calls])
            value = first_json_value(body, reject_duplicate_keys=True, accept=_is_action_list)
            items = value.get("actions", value.get("plan")) if isinstance(value, dict) else value
            if not isinstance(items, list):
                return ParseError(message="expected a list of pick_place actions")
            actions = []
            for item in items:
                if isinstance(item, dict):
                    actions.append(PickPlace(arm=_name(item.get("arm")), box=_name(item.get("box")),
                                             destination=_name(item.get("destination", item.get("dest")))))
                elif isinstance(item, list | tuple) and len(item) == 3:
                    actions.append(PickPlace(arm=_name(item[0]), box=_name(item[1]), destination=_name(item[2])))
                else:
                    return ParseError(message=f"cannot read action {item!r}; expected pick_place(arm, box, destination)")
            return Boxnet3dPlan(actions=actions)
        except DuplicateKey as exc:
            return ParseError(code="duplicate_key", message=f"an object in the answer repeats the key {exc.key!r}")
        except Exception as exc:  # a parser turns any text into a verdict (deep nesting, NUL bytes, ...)
            return ParseError(message=f"no pick_place actions found: {str(exc)[:120] or type(exc).__name__}")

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


def _dist(a: list[float], b: list[float]) -> float:
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
