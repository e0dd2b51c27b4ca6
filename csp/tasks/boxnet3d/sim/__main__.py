"""`python -m csp.tasks.boxnet3d.sim ID [--frames DIR] [--still PNG]`: one closed-loop trial with the reference planner.

Prints the trial record as JSON; `--frames` writes PNG frames and `run.gif` there, `--still`
one PNG of the starting scene. Meant for looking at a run without a display.
"""

from __future__ import annotations

import argparse
import sys

from csp.tasks.boxnet3d.models import Boxnet3dInstance
from csp.tasks.store import SpecError, find_instance_of


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m csp.tasks.boxnet3d.sim", description=__doc__.splitlines()[0])
    ap.add_argument("instance", help="instance id (t1_00) or YAML path")
    ap.add_argument("--perception", choices=("state", "camera"), default="state")
    ap.add_argument("--slip-prob", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=None, help="slip RNG seed (default: the instance seed)")
    ap.add_argument("--max-steps", type=int, default=60)
    ap.add_argument("--frames", default=None, help="folder for PNG frames and run.gif")
    ap.add_argument("--frame-every", type=int, default=24, help="physics steps between frames")
    ap.add_argument("--still", default=None, help="write one PNG of the starting scene here")
    ap.add_argument("--gui", action="store_true", help="open the PyBullet GUI when a display exists")
    args = ap.parse_args(argv)
    try:
        inst = find_instance_of(Boxnet3dInstance, "boxnet3d", args.instance)
    except SpecError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from csp.tasks.boxnet3d.sim.loop import run_trial
    from csp.tasks.boxnet3d.solver import solve_request

    if args.still:
        from csp.tasks.boxnet3d.sim.frames import render_still
        from csp.tasks.boxnet3d.sim.scene import Scene

        with Scene(inst) as scene:
            print(f"still: {render_still(scene, args.still)}", file=sys.stderr)
    result = run_trial(inst, solve_request, perception=args.perception, slip_prob=args.slip_prob, seed=args.seed,
                       max_steps=args.max_steps, frames_dir=args.frames, frame_every=args.frame_every, gui=args.gui)
    print(result.model_dump_json(indent=2, exclude={"frames"}))
    return 0 if result.success else 1


if __name__ == "__main__":
    raise SystemExit(main())
