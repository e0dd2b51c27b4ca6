"""SayCan (the LLM's likelihood x the simulator's feasibility over the task's candidates), one action at a time.

No implementation for these tasks was published; the choices made here:

* Candidates are the task's incremental-interface actions in the current state (`legal_actions`),
  never a solver's: the legal actions of the task's simulator on the discrete tasks; on the motion
  tasks each robot's skill library computed from the instance geometry alone (wait, moves to its
  goal region, to points offset from obstacle corners by radius + clearance, to a fixed lattice;
  csp.motion.skills); on Shape Formation each box onto evenly spaced points along its
  colour's outline at a fixed grid of phases (csp.tasks.shape_formation.slots). On multi-robot tasks a
  joint step is built action by action: robots that already act in the step are left out, and
  once the step has an action the pseudo-action `end step` is offered too; single-robot tasks
  take one action per step.
* Likelihood (one LLM call per decision, over every candidate): with `scoring: logprobs` the LLM
  is asked for the index of the best candidate and the probabilities of the index tokens among
  its top log-probabilities are used; when the provider returns none, or with `scoring: ranking`,
  the LLM ranks the candidates (RankActions) and the candidate at position r gets
  `rank_decay ** r`. The pre-filter to `k` is the LLM's own: only its k most likely candidates
  keep a likelihood, the rest get 0. No distance, bound or plan of a solver is used.
* Feasibility (the affordance) from the simulator alone: 0 when `apply_step` rejects the step
  built so far plus the candidate, `revisit_factor` when it is legal but leads back to a state
  this episode has already been in (no progress), else 1; `end step` is 1.
* The best score is taken; a best score of 0 ends the step (or the episode, if the step is empty).
* Stop at the goal, when nothing feasible is left, or after `max_steps[task]` joint steps
  (`max_steps.default` for tasks not named, else the task's own `step_limit`). The answer is `task.assemble` of the executed steps.
"""

from __future__ import annotations

import math
import pickle
import re
from typing import Any, ClassVar, Literal

import dspy

from csp.episode import END_STEP, history_text, try_step
from csp.methods.registry import register_method
from csp.methods.result import MethodResult, StepChoice, Transcript
from csp.methods.stepwise import episode, incremental, step_limit
from csp.provenance import Role
from csp.signatures import RankActions
from csp.tasks.base import Action, Instance, Task

# Where each candidate's likelihood comes from: the LLM's ranking, or its log-probabilities of each index.
LikelihoodSource = Literal["ranking", "logprobs"]


@register_method("saycan")
class SayCan(dspy.Module):
    """SayCan over the incremental interface (its `rank` predictor is served by the task model)."""

    ROLES: ClassVar[dict[str, Role]] = {"rank": "task"}
    STEPWISE: ClassVar[bool] = True  # plans through the task's own action texts: no variant renames them

    def __init__(self, task: Task, *, k: int = 5, scoring: LikelihoodSource = "ranking",
                 max_steps: dict[str, int] | int | None = None, rank_decay: float = 0.25, revisit_factor: float = 0.5):
        super().__init__()
        if k < 1:
            raise ValueError("k must be at least 1")
        self.task = task
        self.k = k
        self.scoring = scoring
        self.max_steps = step_limit(task, max_steps)
        self.rank_decay = rank_decay
        self.revisit_factor = revisit_factor
        self.rank = dspy.Predict(RankActions)

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> MethodResult:
        if problem is None:
            raise ValueError("saycan needs the instance (problem=...) to simulate actions")
        task, instance = self.task, problem
        trace = Transcript()
        visited = {_key(incremental(task).initial_state(instance))}

        def next_step(state: Any, steps: list[list[Action]], step_no: int) -> list[Action]:
            partial: list[Action] = []
            legal = incremental(task).legal_actions(instance, state)  # the state's, for every decision of the step
            while True:
                chosen = self._decide(question, instance, state, steps, partial, visited, trace, step_no, legal)
                if chosen is None:
                    break
                partial.append(chosen)
                if not task.multi_robot:
                    break
            if partial:
                visited.add(_key(try_step(incremental(task), instance, state, partial)[0]))
            return partial

        return episode(task, instance, self.max_steps, next_step, trace, no_step="no_feasible_action")

    # -- one decision ------------------------------------------------------------------------
    def _candidates(self, instance: Instance, state: Any, partial: list[Action],
                    legal: list[Action] | None = None) -> list[Action]:
        """Every legal action (`legal`: the state's, when already listed) of a robot not yet acting in the step,
        plus `end step` once a step has an action."""
        busy = {a.robot for a in partial}
        listed = incremental(self.task).legal_actions(instance, state) if legal is None else legal
        pool = [a for a in listed if a.robot not in busy]
        if partial and self.task.multi_robot:
            pool.append(Action(text=END_STEP, robot="", data=None))
        return pool

    def _feasibility(self, instance: Instance, state: Any, partial: list[Action], action: Action,
                     visited: set[bytes]) -> float:
        if action.text == END_STEP:
            return 1.0
        after, error = try_step(incremental(self.task), instance, state, [*partial, action])
        if error is not None:
            return 0.0
        return self.revisit_factor if _key(after) in visited else 1.0

    def _decide(self, question: str, instance: Instance, state: Any, steps: list[list[Action]],
                partial: list[Action], visited: set[bytes], trace: Transcript, step_no: int,
                legal: list[Action] | None = None) -> Action | None:
        candidates = self._candidates(instance, state, partial, legal)
        if not candidates or (len(candidates) == 1 and candidates[0].text == END_STEP):
            return None
        texts = [a.text for a in candidates]
        history = history_text(steps, partial)
        described = incremental(self.task).describe_state(instance, state)
        likelihood, source = None, "ranking"
        if self.scoring == "logprobs":
            likelihood = self._logprob_likelihood(question, history, described, texts)
            source = "logprobs" if likelihood is not None else "ranking (no log-probabilities returned)"
        if likelihood is None:
            ranking = self.rank(question=question, history=history, state=described, candidates=texts).ranking
            likelihood = self._ranking_likelihood(ranking, len(texts))
        likelihood = top_k(likelihood, self.k)
        feasibility = [self._feasibility(instance, state, partial, a, visited) if p > 0 else 0.0
                       for a, p in zip(candidates, likelihood, strict=True)]
        scores = [p * f for p, f in zip(likelihood, feasibility, strict=True)]
        best = max(range(len(scores)), key=lambda i: (scores[i], -i))
        chosen = candidates[best] if scores[best] > 0 else None
        trace.append(StepChoice(round=step_no, candidates=texts, likelihood=likelihood, likelihood_source=source,
                                feasibility=feasibility, scores=scores, chosen=chosen.text if chosen else None))
        return None if chosen is None or chosen.text == END_STEP else chosen

    def _ranking_likelihood(self, ranking: Any, n: int) -> list[float]:
        """`rank_decay ** position` for ranked candidates (a repeated index counts once); unranked ones 0."""
        scores = [0.0] * n
        position = 0
        for index in ranking if isinstance(ranking, list) else []:
            if isinstance(index, int) and not isinstance(index, bool) and 0 <= index < n and scores[index] == 0.0:
                scores[index] = self.rank_decay ** position
                position += 1
        return scores

    def _logprob_likelihood(self, question: str, history: str, state: str, texts: list[str]) -> list[float] | None:
        """Probabilities of each candidate's index as the LLM's first answer token, or None without logprobs."""
        lm = self.rank.lm or dspy.settings.lm
        options = "\n".join(f"{i}: {t}" for i, t in enumerate(texts))
        prompt = (f"{question}\n\nActions so far:\n{history}\n\nCurrent state:\n{state}\n\nCandidate next actions:\n"
                  f"{options}\n\nReply with the number of the best next action only.")
        try:
            outputs = lm(prompt, logprobs=True, top_logprobs=20)
        except Exception:  # a provider without logprobs support: fall back to ranking
            return None
        return likelihood_from_logprobs(outputs[0] if outputs else None, len(texts))


def top_k(likelihood: list[float], k: int) -> list[float]:
    """The k largest likelihoods kept (ties: the earlier candidate), the rest set to 0: the LLM's own pre-filter."""
    keep = set(sorted((i for i, p in enumerate(likelihood) if p > 0), key=lambda i: (-likelihood[i], i))[:k])
    return [p if i in keep else 0.0 for i, p in enumerate(likelihood)]


def _key(state: Any) -> bytes:
    return pickle.dumps(state)


def likelihood_from_logprobs(output: Any, n: int) -> list[float] | None:
    """Per-candidate probability from the top log-probabilities of the first answer token."""
    logprobs = output.get("logprobs") if isinstance(output, dict) else None
    content = getattr(logprobs, "content", None) if not isinstance(logprobs, dict) else logprobs.get("content")
    if not content:
        return None
    first = content[0]
    top = first.get("top_logprobs") if isinstance(first, dict) else getattr(first, "top_logprobs", None)
    probs = [0.0] * n
    for entry in top or []:
        token = entry.get("token") if isinstance(entry, dict) else getattr(entry, "token", "")
        logprob = entry.get("logprob") if isinstance(entry, dict) else getattr(entry, "logprob", None)
        match = re.fullmatch(r"\s*(\d+)\s*", token or "")
        if match and logprob is not None and int(match.group(1)) < n:
            probs[int(match.group(1))] += math.exp(logprob)
    return probs if any(probs) else None
