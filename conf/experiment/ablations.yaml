# @package _global_
# The paper's ablations of CSP: with and without CheckLLM, with and without the Symbolic
# Complexity Checker (the 2 x 2 grid; both on is CSP itself), on the seven tasks of Table I.
#   python -m csp -m experiment=ablations [model=...] [n=...]
# Each cell is reported under its own method label: csp, csp_no_checker, csp_no_complexity and
# csp[use_checker=false,use_complexity=false] (a label names every changed setting, or the conf/method
# entry with exactly those settings), so the four are never pooled into one `csp` column.
hydra:
  sweeper:
    params:
      +task: boxnet,blocksworld,boxlift,gridworld,path_racecars,shape_formation,path_drones
      method: csp
      method.use_checker: true,false
      method.use_complexity: true,false
      model: gpt4o
