# @package _global_
# Prompt optimisers compared: bootstrap, MIPRO and GEPA compile CSP on each task's train split, then the
# compiled program and the plain method run on the test split (n, tiers, ids select its instances).
#   python -m csp.optimize -m experiment=optimizers [model=...] [+task=gridworld,blocksworld] [n=20]
# Each (task, optimizer) job is its own resumable folder under hydra.sweep.dir; the plain method's test
# run is shared by a task's jobs (<sweep dir>/plain/<task>_<method>_<model>), so it is evaluated once. When the sweep
# ends, optimizers.md in the sweep folder compares them (python -m csp.optimize.compare SWEEP_DIR redoes it).
# With model=oracle it runs offline; every table labels those rows as the oracle (not an LLM).
hydra:
  callbacks:
    compare:
      _target_: csp.optimize.compare.WriteComparison
  sweeper:
    params:
      +task: gridworld,blocksworld
      optimizer: bootstrap,mipro,gepa
      method: csp
      model: oracle
      optimize.test: true   # a sweep parameter, so it wins over conf/optimize.yaml's own default
