# @package _global_
# Does a planning toolkit help? CSP and Code Answer, each with and without csp_toolkit, on every task.
#   python -m csp -m experiment=toolkit [model=...] [n=...]
# csp_toolkit and code_answer_toolkit tell TaskLLM the toolkit's API and mount it in the sandbox;
# everything else (CheckLLM, SteerLLM, limits) is that of csp and code_answer.
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones,boxnet_v2,boxnet3d
      method: csp,csp_toolkit,code_answer,code_answer_toolkit
      model: gpt4o
