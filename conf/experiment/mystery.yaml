# @package _global_
# Reasoning or recall? CSP and Code Answer on every task with the plain prompt and with the mystery
# prompt (entities, actions and predicates renamed to per-instance nonsense words; the same rules,
# validator and reference judge both). The report puts plain and mystery side by side.
#   python -m csp -m experiment=mystery [model=...] [n=...]
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones,boxnet_v2,boxnet3d
      method: csp,code_answer
      variant: plain,mystery
      model: gpt4o
  sweep:
    subdir: ${hydra.job.num}_${task.name}_${method.name}_${variant}_${model.id}
