"""Fast Downward on a model's PDDL, run inside the sandbox: the program the sandbox runs for LLM+P.

This file is the sandbox's `main.py` and imports nothing of csp: it reads `domain.pddl`, `problem.pddl` and
`search.json` (the search string and time limit) beside it, runs the planner shown read-only at
/readonly/downward (up_fast_downward's copy), and prints one JSON line after `MARK`: the planner's exit code,
the tail of its log, and the plan when it found one."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

MARK = "CSP_PLANNER_RESULT "
PLANNER = "/readonly/downward/fast-downward.py"


def main() -> None:
    here = os.path.dirname(os.path.abspath(__file__))
    settings = json.loads(open(os.path.join(here, "search.json")).read())
    work = tempfile.mkdtemp()
    plan = os.path.join(work, "plan")
    command = [sys.executable, PLANNER, "--overall-time-limit", f"{int(settings['time_s'])}s",
               "--plan-file", plan, os.path.join(here, "domain.pddl"), os.path.join(here, "problem.pddl"),
               "--search", settings["search"]]
    done = subprocess.run(command, cwd=work, capture_output=True, text=True)
    log = (done.stdout + "\n" + done.stderr).strip()
    found = open(plan).read() if os.path.exists(plan) else None
    print(MARK + json.dumps({"exit_code": done.returncode, "log": log[-3000:], "plan": found}), flush=True)


if __name__ == "__main__":
    main()
