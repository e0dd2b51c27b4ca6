# @package _global_
# The ways LLMs plan with code, on the same tasks and validators: CSP, Code Answer and Only Question beside LLM+P
# (llm_pddl), Thought of Search (tos), AutoToS (autotos) and generalized planning (genplan), plain and mystery.
#   python -m csp -m experiment=planners [model=...] [n=...]
#   python -m csp.report <hydra.sweep.dir>      # success strict and paper, ratio, calls, tokens and $ per solve
# A cell whose method needs what its task lacks is skipped with its one-line reason: llm_pddl a PDDL encoding
# (PDDL families, blocksworld, gridworld), tos and autotos a finite step-wise action set (no motion tasks), genplan
# a discrete open-loop task with a train split; the four run with the plain prompt only. genplan writes one program per
# run, so its cost per solved instance is the family's, amortised.
hydra:
  sweeper:
    params:
      +task: blocksworld,gridworld,boxnet,boxnet_v2,boxnet3d,boxlift,shape_formation,path_racecars,path_drones,pddl_blocksworld,pddl_gripper,pddl_ferry,pddl_miconic,pddl_hanoi,pddl_logistics
      method: csp,code_answer,only_question,llm_pddl,tos,autotos,genplan
      variant: plain,mystery
      model: gpt4o
  sweep:
    subdir: ${hydra.job.num}_${task.name}_${method.name}_${variant}_${model.id}
