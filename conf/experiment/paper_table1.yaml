# @package _global_
# Table I of the paper: the seven tasks x CSP and the five baselines, GPT-4o, 140 instances each.
#   python -m csp -m experiment=paper_table1 [model=claude] [n=20]
# Every (task, method) pair is one resumable run folder under hydra.sweep.dir; re-running the
# same command with the same hydra.sweep.dir skips finished instances. The ablations (no
# CheckLLM, no complexity checker) are experiment=ablations.
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones
      method: csp,only_question,code_answer,code_interpreter,saycan,hmas2
      model: gpt4o
