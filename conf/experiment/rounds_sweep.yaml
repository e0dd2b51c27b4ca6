# @package _global_
# The paper's sweep of CSP's round limit, 1..5 (1 round is Code Answer plus the sandbox), on every
# task of Table I with GPT-4o. Run it as a multirun:
#   python -m csp -m experiment=rounds_sweep [model=...] [n=...]
# Each (task, rounds) pair is one resumable run folder under hydra.sweep.dir.
# Reported as csp[max_rounds=N] (3 is csp itself), one column each; the rounds plot joins them.
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones
      method: csp
      method.max_rounds: 1,2,3,4,5
      model: gpt4o
