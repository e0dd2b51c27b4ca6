# @package _global_
# Success against task complexity (the paper's scaling figure): CSP, Code Answer and Only Question
# over every tier of the seven tasks of Table I (7 tiers, or 14 for Blocksworld and BoxLift).
#   python -m csp -m experiment=complexity_scaling [model=...] [n=...]
# One run folder per (task, method) holds every tier: each result line carries its tier, and
# `python -m csp.report` plots success against it. Use tiers=[1,2] to restrict the tiers.
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones
      method: csp,code_answer,only_question
      model: gpt4o
