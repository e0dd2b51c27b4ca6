"""The released Blocksworld checker (run_Blocksworld_RoboSteer_test.py: validate_response), re-stated.

Reading: the extraction of `csp.published.paper` (last span, else the marked re-extraction),
stripped and split on `\\n`. Every line must split on whitespace into exactly six words
`Move X from S to D` (case-sensitive keywords). `S` and `D` gain a `stack` prefix unless they
contain `stack`, and must then name a stack of the instance (`stack1`...); `X` must be the top
block of `S`, exactly as written (case-sensitive). The move pops and pushes, so a top block
moved onto its own stack is a no-op that passes. Success: the non-empty stacks equal the goal's.
So `1. Move ...`, `move`, lowercase blocks, `from stack 4`, trailing periods, prose and blank
lines between moves all fail, as they do in the released code. It never raises.
"""

from __future__ import annotations

from csp.published.paper import extracted, too_long
from csp.tasks.base import Verdict
from csp.tasks.blocksworld.models import BlocksworldInstance


def check(instance: BlocksworldInstance, text: str) -> Verdict:
    """The released checker's verdict on a response."""
    if (long := too_long(text)) is not None:
        return long
    state = {f"stack{k + 1}": list(s) for k, s in enumerate(instance.initial)}
    lines = extracted(text).strip().split("\n")
    for step, line in enumerate(lines):
        parts = line.split()
        if len(parts) != 6 or parts[0] != "Move" or parts[2] != "from" or parts[4] != "to":
            return Verdict.fail("malformed", f"line {step + 1} is not exactly 'Move X from S to D': {line[:80]!r}", step)
        block, source, dest = parts[1], parts[3], parts[5]
        source = source if "stack" in source else "stack" + source
        dest = dest if "stack" in dest else "stack" + dest
        if source not in state or dest not in state:
            return Verdict.fail("unknown_stack", f"line {step + 1}: {line.strip()!r} names no stack of this world", step)
        if not state[source] or state[source][-1] != block:
            return Verdict.fail("not_top_block", f"line {step + 1}: {block} is not the top block of {source}", step)
        state[dest].append(state[source].pop())
    have = {k: v for k, v in state.items() if v}
    want = {f"stack{k + 1}": list(s) for k, s in enumerate(instance.goal) if s}
    if have != want:
        return Verdict.fail("goal_not_reached", "the final state does not match the goal state", len(lines) - 1)
    return Verdict.ok(f"goal reached in {len(lines)} moves", cost=float(len(lines)))
