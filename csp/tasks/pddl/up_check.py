"""The independent validator: unified-planning's sequential plan validator on the same texts."""

from __future__ import annotations

from csp.tasks.pddl.models import GroundAction
from csp.tasks.pddl.reader import up_problem
from csp.tasks.pddl.up_text import csp_name


def up_valid(domain_text: str, problem_text: str, steps: list[GroundAction]) -> bool:
    """Whether unified-planning judges the plan valid (a step it cannot even build is invalid)."""
    from unified_planning.plans import ActionInstance, SequentialPlan
    from unified_planning.shortcuts import PlanValidator, get_environment

    get_environment().credits_stream = None
    problem = up_problem(domain_text, problem_text)
    actions = {a.name.lower(): a for a in problem.actions}
    objects = {csp_name(o.name): o for o in problem.all_objects}
    try:
        plan = SequentialPlan([ActionInstance(actions[s.name], tuple(objects[o] for o in s.args)) for s in steps])
    except Exception:  # an unknown action or object, a wrong arity or type: no such plan exists
        return False
    with PlanValidator(name="sequential_plan_validator") as validator:
        return bool(validator.validate(problem, plan).status.name == "VALID")
