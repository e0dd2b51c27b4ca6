"""Blocksworld reference solver versus Fast Downward (optimal A* with LM-cut) on the frozen instances.

`python -m csp.bench blocksworld [--limit 60] [--ids t13_00 t14_03] [--no-fd]` prints, per solver,
the instances proven optimal within the per-instance time limit, whether plan lengths agree where
both finish, and total wall time with the ratio.
"""

from __future__ import annotations

import argparse
import importlib.resources
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pydantic import BaseModel

from csp.tasks.blocksworld import search
from csp.tasks.blocksworld.models import BlocksworldInstance
from csp.tasks.store import instances_of

DOMAIN = """(define (domain fixed-stacks)
  (:requirements :strips :typing :equality)
  (:types place - object block base - place)
  (:predicates (on ?b - block ?p - place) (clear ?p - place))
  (:action move
    :parameters (?b - block ?from - place ?to - place)
    :precondition (and (on ?b ?from) (clear ?b) (clear ?to) (not (= ?b ?to)) (not (= ?from ?to)))
    :effect (and (on ?b ?to) (clear ?from) (not (on ?b ?from)) (not (clear ?to)))))
"""


class Outcome(BaseModel):
    """One solver's result on one instance; CPU seconds too, since wall time on a busy machine lies."""

    proven: bool
    cost: int | None
    seconds: float
    cpu_seconds: float


def problem_pddl(inst: BlocksworldInstance) -> str:
    """The instance as a PDDL problem: each stack a base place, blocks stacked on bases or blocks."""
    blocks = inst.blocks()
    bases = [f"base{k + 1}" for k in range(inst.n_stacks)]

    def facts(stacks: tuple[tuple[str, ...], ...]) -> list[str]:
        out = []
        for base, stack in zip(bases, stacks, strict=True):
            below = base
            for b in stack:
                out.append(f"(on {b.lower()} {below})")
                below = b.lower()
            out.append(f"(clear {below})")
        return out

    init = facts(tuple(tuple(s) for s in inst.initial))
    goal = [f for f in facts(inst.goal_stacks()) if f.startswith("(on")]
    goal += [f"(clear {bases[k]})" for k, s in enumerate(inst.goal_stacks()) if not s]
    return (
        f"(define (problem {inst.id.replace('_', '-')}) (:domain fixed-stacks)\n"
        f"  (:objects {' '.join(b.lower() for b in blocks)} - block {' '.join(bases)} - base)\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {' '.join(goal)})))\n"
    )


def run_fast_downward(inst: BlocksworldInstance, limit: float) -> Outcome:
    """Fast Downward's optimal A* with LM-cut, translation included in the wall time."""
    driver = importlib.resources.files("up_fast_downward").joinpath("downward/fast-downward.py")
    with tempfile.TemporaryDirectory(prefix="csp-fd-") as tmp, importlib.resources.as_file(driver) as fd:
        work = Path(tmp)
        (work / "domain.pddl").write_text(DOMAIN)
        (work / "problem.pddl").write_text(problem_pddl(inst))
        plan = work / "plan"
        cmd = [sys.executable, str(fd), "--overall-time-limit", f"{int(limit)}s", "--overall-memory-limit", "3G",
               "--plan-file", str(plan), str(work / "domain.pddl"), str(work / "problem.pddl"),
               "--search", "astar(lmcut())"]
        start = time.perf_counter()
        cpu_start = _children_cpu()
        # Its own session, so a timeout can stop the search process the driver spawned, too.
        proc = subprocess.Popen(cmd, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        killed = False
        try:
            # Fast Downward enforces its limit in CPU seconds; this wall guard only catches a hang.
            proc.wait(timeout=limit * 20 + 60)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
            killed = True
        seconds = time.perf_counter() - start
        # A killed search is never reaped by its driver, so its CPU time is lost: count the full limit.
        cpu = limit if killed else _children_cpu() - cpu_start
        if not plan.exists():
            return Outcome(proven=False, cost=None, seconds=seconds, cpu_seconds=cpu)
        steps = [ln for ln in plan.read_text().splitlines() if ln.startswith("(")]
        found = re.search(r"cost = (\d+)", plan.read_text())
        cost = int(found.group(1)) if found else len(steps)
        return Outcome(proven=True, cost=cost, seconds=seconds, cpu_seconds=cpu)


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_ours(inst: BlocksworldInstance, limit: float) -> Outcome:
    start, cpu_start = time.perf_counter(), time.process_time()
    ints = [[ord(b) - 65 for b in s] for s in inst.initial]
    goal = [[ord(b) - 65 for b in s] for s in inst.goal_stacks()]
    result = search.solve(tuple(map(tuple, ints)), tuple(map(tuple, goal)), time_limit=limit)
    return Outcome(proven=result.proven, cost=result.cost, seconds=time.perf_counter() - start,
                   cpu_seconds=time.process_time() - cpu_start)


def _row(o: Outcome) -> str:
    return f"{o.cost!s:>4} {o.seconds:7.2f}s wall {o.cpu_seconds:7.2f}s cpu {'proven' if o.proven else '-'}"


def main(argv: list[str]) -> int:
    """Run both solvers on the chosen instances and print the comparison."""
    parser = argparse.ArgumentParser(prog="python -m csp.bench blocksworld", description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=60.0, help="per-instance time limit in seconds")
    parser.add_argument("--ids", nargs="*", help="instance ids to run (default: all 140)")
    parser.add_argument("--no-fd", action="store_true", help="run only our solver")
    parser.add_argument("--quiet", action="store_true", help="no per-instance lines")
    args = parser.parse_args(argv)
    instances = [i for i in instances_of(BlocksworldInstance, "blocksworld") if not args.ids or i.id in set(args.ids)]
    if not instances:
        print("no instances match --ids", file=sys.stderr)
        return 2
    ours: list[Outcome] = []
    fds: list[Outcome | None] = []
    for inst in instances:
        mine = run_ours(inst, args.limit)
        other = None if args.no_fd else run_fast_downward(inst, args.limit)
        ours.append(mine)
        fds.append(other)
        if not args.quiet:
            print(f"{inst.id:8} ours {_row(mine)}" + ("" if other is None else f"  fd {_row(other)}"), flush=True)
    n = len(instances)
    t_ours, c_ours = sum(o.seconds for o in ours), sum(o.cpu_seconds for o in ours)
    print(f"\ninstances: {n}, per-instance limit {args.limit:g} s (ours: wall clock; Fast Downward: CPU)")
    print(f"ours:          proven {sum(o.proven for o in ours)}/{n}, total {t_ours:.1f} s wall, {c_ours:.1f} s CPU")
    if not args.no_fd:
        done = [f for f in fds if f is not None]
        t_fd, c_fd = sum(f.seconds for f in done), sum(f.cpu_seconds for f in done)
        both = [(o, f) for o, f in zip(ours, done, strict=True) if o.proven and f.proven]
        equal = sum(o.cost == f.cost for o, f in both)
        print(f"fast downward: proven {sum(f.proven for f in done)}/{n}, total {t_fd:.1f} s wall, {c_fd:.1f} s CPU")
        print(f"equal lengths where both proved: {equal}/{len(both)}")
        print(f"time ratio fast downward / ours: {t_fd / max(t_ours, 1e-9):.1f} wall, "
              f"{c_fd / max(c_ours, 1e-9):.1f} CPU")
        if equal != len(both):
            print("MISMATCH: plan lengths differ; one solver is wrong", file=sys.stderr)
            return 1
    return 0
