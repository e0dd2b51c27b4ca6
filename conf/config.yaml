# python -m csp +task=<task> [model=<model>] [method=<method>] [n=3] [tiers=[1,2]] [ids=[t1_00]]
defaults:
  - model: oracle
  - method: csp
  - _self_
  - experiment: null   # a paper grid from conf/experiment/, run with -m

split: test          # test (the 140 frozen instances), train, dev, or published (after import)
n: null              # evaluate only the first n selected instances
tiers: null          # e.g. [1,2]
ids: null            # e.g. [t1_00,t3_04]
seed: 0              # rollout seed: bypasses the response cache for repeated samples when changed
variant: plain       # plain | mystery (entities, actions and predicates renamed per instance; csp.variants)

runner:
  concurrency: 8     # instances evaluated at once
  sandbox_concurrency: null   # this run's programs at once (default: the process's bound, the number of cores)
  max_rpm: null      # LM requests per minute across all instances
  max_cost_usd: null # stop starting instances once this much is spent
  backend: thread    # thread | ray
  ray_address: null  # ray.init(address=...) for an existing cluster; null: a fresh local instance
  progress: true
  estimate: false    # true: print the bill (calls, tokens, dollars with and without prompt caching), call no model
  estimate_from: null  # an earlier run folder: the estimate assumes its rounds and reply lengths

sandbox:
  allow_unsafe_mode: null   # unshare | subprocess: run generated programs so anyway where that mode leaves the harness open (README, Sandbox)

hydra:
  run:
    dir: outputs/${task.name}/${method.name}/${model.id}/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}_${task.name}_${method.name}_${model.id}
  job:
    chdir: false
