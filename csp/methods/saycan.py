"""SayCan (K candidates scored by LLM likelihood x simulator feasibility), built one action at a time.

No implementation for these tasks was published; the choices made here:

* Actions come from the task's incremental interface (`legal_actions`; for the motion tasks one
  waypoint per robot among the visibility-graph vertices it sees and the nearest point of its
  goal, or a wait). The plan is built one action at a time. On multi-robot tasks a joint step is
  built action by action: robots that already act in the step are left out, and once the step
  has an action the pseudo-action `end step` is offered too (feasibility 1); single-robot tasks
  take one action per step.
* Candidates: when more than `k` actions remain, the `k` kept are those with the lowest
  `distance_to_goal` after the action alone from the current state (actions illegal even alone
  last; ties keep the task's order). This is an affordance-style pre-filter, not the LLM's
  choice, so one LLM call scores each decision.
* Likelihood: with `scoring: logprobs` the LLM is asked for the index of the best candidate and
  the probabilities of the index tokens among its top log-probabilities are used; when the
  provider returns none, or with `scoring: ranking`, the LLM ranks the candidates (RankActions)
  and the candidate at position r gets `rank_decay ** r` (unranked ones `rank_decay ** k`).
* Feasibility from the simulator: 0 when `apply_step` rejects the step built so far plus the
  candidate, `regress_factor` when it is legal but increases `distance_to_goal`, else 1. Waiting
  and sideways moves are not penalised: the LLM's preference decides among legal actions unless
  one moves away from the goal.
* The best score is taken; a best score of 0 ends the step (or the episode, if the step is empty).
* Stop at the goal, when nothing feasible is left, or after `max_steps[task]` joint steps
  (`max_steps.default` for tasks not named). The answer is `task.assemble` of the executed steps.
"""

from __future__ import annotations

import math
import re
from typing import Any, Literal

import dspy

from csp.methods.base import StepRecord
from csp.methods.stepwise import finish, history_text, step_limit, try_step
from csp.signatures import RankActions
from csp.tasks.base import Action, Instance, Task

END_STEP = "end step"
Scoring = Literal["ranking", "logprobs"]


class SayCan(dspy.Module):
    """SayCan over the incremental interface (role: `rank`, answered by the task model)."""

    def __init__(self, task: Task, *, k: int = 5, scoring: Scoring = "ranking", max_steps: dict[str, int] | int = 50,
                 rank_decay: float = 0.25, regress_factor: float = 0.5):
        super().__init__()
        if k < 1:
            raise ValueError("k must be at least 1")
        self.task = task
        self.k = k
        self.scoring = scoring
        self.max_steps = step_limit(task, max_steps)
        self.rank_decay = rank_decay
        self.regress_factor = regress_factor
        self.rank = dspy.Predict(RankActions)

    def forward(self, question: str, problem: Instance | None = None, **_: object) -> dspy.Prediction:
        if problem is None:
            raise ValueError("saycan needs the instance (problem=...) to simulate actions")
        task, instance = self.task, problem
        state = task.initial_state(instance)
        steps: list[list[Action]] = []
        trace: list[StepRecord] = []
        stop = "step_limit"
        for step_no in range(self.max_steps):
            if task.is_goal(instance, state):
                stop = "goal"
                break
            partial: list[Action] = []
            while True:
                chosen = self._decide(question, instance, state, steps, partial, trace, step_no)
                if chosen is None:
                    break
                partial.append(chosen)
                if not task.multi_robot:
                    break
            if not partial:
                stop = "no_feasible_action"
                break
            state, error = try_step(task, instance, state, partial)
            if error is not None:  # cannot happen: every chosen action was feasible with the ones before
                raise RuntimeError(f"saycan built an illegal step: {error.message}")
            steps.append(partial)
        else:
            if task.is_goal(instance, state):
                stop = "goal"
        return finish(task, instance, steps, trace, stop_reason=stop)

    # -- one decision ------------------------------------------------------------------------
    def _candidates(self, instance: Instance, state: Any, partial: list[Action]) -> list[Action]:
        """The k pre-filtered candidates (see the module docstring), plus `end step` once a step has an action."""
        busy = {a.robot for a in partial}
        pool = [a for a in self.task.legal_actions(instance, state) if a.robot not in busy]

        def alone(item: tuple[int, Action]) -> tuple[int, float, int]:
            after, error = try_step(self.task, instance, state, [item[1]])
            return (1, 0.0, item[0]) if error else (0, self.task.distance_to_goal(instance, after), item[0])

        kept = [a for _, a in sorted(enumerate(pool), key=alone)[: self.k]] if len(pool) > self.k else pool
        if partial and self.task.multi_robot:
            kept.append(Action(text=END_STEP, robot="", data=None))
        return kept

    def _feasibility(self, instance: Instance, state: Any, partial: list[Action], action: Action) -> float:
        if action.text == END_STEP:
            return 1.0
        before = try_step(self.task, instance, state, partial)[0] if partial else state
        after, error = try_step(self.task, instance, state, [*partial, action])
        if error is not None:
            return 0.0
        regress = self.task.distance_to_goal(instance, after) > self.task.distance_to_goal(instance, before) + 1e-9
        return self.regress_factor if regress else 1.0

    def _decide(self, question: str, instance: Instance, state: Any, steps: list[list[Action]],
                partial: list[Action], trace: list[StepRecord], step_no: int) -> Action | None:
        candidates = self._candidates(instance, state, partial)
        if not candidates or (len(candidates) == 1 and candidates[0].text == END_STEP):
            return None
        texts = [a.text for a in candidates]
        history = history_text(steps, partial)
        described = self.task.describe_state(instance, state)
        likelihood, source = None, "ranking"
        if self.scoring == "logprobs":
            likelihood = self._logprob_likelihood(question, history, described, texts)
            source = "logprobs" if likelihood is not None else "ranking (no log-probabilities returned)"
        if likelihood is None:
            ranking = self.rank(question=question, history=history, state=described, candidates=texts).ranking
            likelihood = self._ranking_likelihood(ranking, len(texts))
        feasibility = [self._feasibility(instance, state, partial, a) for a in candidates]
        scores = [p * f for p, f in zip(likelihood, feasibility, strict=True)]
        best = max(range(len(scores)), key=lambda i: (scores[i], -i))
        chosen = candidates[best] if scores[best] > 0 else None
        trace.append(StepRecord(kind="saycan", round=step_no, data={
            "candidates": texts, "likelihood": likelihood, "likelihood_source": source,
            "feasibility": feasibility, "scores": scores, "chosen": chosen.text if chosen else None}))
        return None if chosen is None or chosen.text == END_STEP else chosen

    def _ranking_likelihood(self, ranking: Any, n: int) -> list[float]:
        """`rank_decay ** position` for ranked candidates; unranked ones score below every ranked one."""
        scores = [self.rank_decay ** n] * n
        position = 0
        for index in ranking if isinstance(ranking, list) else []:
            if isinstance(index, int) and 0 <= index < n and scores[index] == self.rank_decay ** n:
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
