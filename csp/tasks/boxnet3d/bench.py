"""BoxNet-3D simulation speed: simulated seconds per wall second and wall seconds per trial, per arm count.

`python -m csp.bench boxnet3d [--trials 3] [--perception state|camera] [--slip-prob 0.1]` runs the
first trials of every tier in closed loop with the reference planner and prints, per arm count,
success, actions, re-plans, slips, wall and CPU seconds per trial and simulated seconds per wall
(and per CPU) second. CPU time is printed beside wall time because a shared machine inflates the
latter.
"""

from __future__ import annotations

import argparse
import time

from csp.tasks.boxnet3d.models import Boxnet3dInstance, Boxnet3dLimits, Boxnet3dTier
from csp.tasks.boxnet3d.sim.loop import run_trial
from csp.tasks.boxnet3d.solver import solve_request
from csp.tasks.store import instances_of, load_spec


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m csp.bench boxnet3d", description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=3, help="trials per arm count (the first ids of each tier)")
    ap.add_argument("--perception", choices=("state", "camera"), default="state")
    ap.add_argument("--slip-prob", type=float, default=None, help="default: the task spec's limit")
    args = ap.parse_args(argv)
    spec = load_spec("boxnet3d")
    limits = spec.limits_as(Boxnet3dLimits)
    slip = limits.slip_prob if args.slip_prob is None else args.slip_prob
    instances = instances_of(Boxnet3dInstance, "boxnet3d")
    print(f"boxnet3d closed loop, reference planner, perception={args.perception}, slip_prob={slip}, "
          f"{args.trials} trial(s) per arm count")
    print(f"{'arms':>4} {'boxes':>5} {'ok':>5} {'actions':>8} {'ref':>5} {'replans':>7} {'slips':>5} "
          f"{'wall s/trial':>12} {'cpu s/trial':>11} {'sim s/trial':>11} {'sim/wall':>8} {'sim/cpu':>7}")
    for tier in range(1, len(spec.tiers) + 1):
        chosen = [i for i in instances if i.tier == tier][: args.trials]
        wall = cpu = sim = 0.0
        ok = actions = ref = replans = slips = 0
        for inst in chosen:
            c0 = time.process_time()
            r = run_trial(inst, solve_request, perception=args.perception, slip_prob=slip,
                          max_steps=limits.max_steps)
            cpu += time.process_time() - c0
            wall += r.wall_seconds
            sim += r.sim_seconds
            ok += r.success
            actions += r.actions_used
            ref += int(inst.reference.cost) if inst.reference else 0
            replans += r.replans
            slips += r.slips
        n = max(len(chosen), 1)
        params = spec.tier_params(tier, Boxnet3dTier)
        print(f"{params.arms:>4} {params.boxes:>5} {ok:>2}/{len(chosen):<2} "
              f"{actions / n:>8.1f} {ref / n:>5.1f} {replans / n:>7.1f} {slips / n:>5.1f} {wall / n:>12.2f} "
              f"{cpu / n:>11.2f} {sim / n:>11.2f} {sim / max(wall, 1e-9):>8.2f} {sim / max(cpu, 1e-9):>7.2f}")
    return 0
