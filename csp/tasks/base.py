"""The Task contract, its data models and the task registry, under the one name every module imports them by.

They live in `csp.tasks.models` (the data), `csp.tasks.contract` (the Task ABC and its Protocols),
`csp.tasks.offers` (what a family declares beyond the core) and `csp.tasks.registry` (finding tasks
by name, typing their specs); this module re-exports them.
"""

from csp.tasks.contract import (
    ClosedLoopTask,
    ConfigurableTask,
    FactTask,
    FollowReference,
    IllegalAction,
    InstanceIn,
    InstanceT,
    MysteryTask,
    PlanIn,
    PlanT,
    RankingHint,
    ReferenceOrder,
    RejectedInstance,
    ReplayableTask,
    StepwiseTask,
    Task,
)
from csp.tasks.models import (
    Action,
    Instance,
    NoLimits,
    ParameterModels,
    ParamsT,
    ParseError,
    Plan,
    Planner,
    PlanRequest,
    Reference,
    Scoring,
    SplitSpec,
    TaskSpec,
    TrialRecord,
    Verdict,
)
from csp.tasks.offers import FamilyOffers, PaperReading, PublishedFigures
from csp.tasks.registry import (
    TaskClassT,
    UnknownTask,
    all_task_names,
    get_task,
    offered,
    register,
    register_family,
    task_names,
    validate_spec,
)

__all__ = [
    "Action", "ClosedLoopTask", "ConfigurableTask", "FactTask", "FamilyOffers", "FollowReference", "IllegalAction",
    "Instance", "InstanceIn", "InstanceT", "MysteryTask", "NoLimits", "PaperReading", "ParameterModels", "ParamsT",
    "ParseError", "Plan", "PlanIn", "PlanRequest", "PlanT", "Planner", "PublishedFigures", "RankingHint", "Reference",
    "ReferenceOrder", "RejectedInstance",
    "ReplayableTask", "Scoring", "SplitSpec", "StepwiseTask", "Task", "TaskClassT", "TaskSpec", "TrialRecord",
    "UnknownTask", "Verdict", "all_task_names", "get_task", "offered", "register", "register_family",
    "task_names", "validate_spec",
]
