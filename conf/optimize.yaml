# python -m csp.optimize +task=<task> model=<model> [method=csp] optimizer=bootstrap|mipro|gepa
defaults:
  - config
  - optimizer: bootstrap
  - _self_

train_per_tier: 2     # train instances per tier (split train: seeds of its own, never a test instance)
dev_per_tier: 1       # dev instances per tier, to measure before and after

optimize:
  max_cost_usd: null  # stop at this spend (every attempt on the folder counts), keeping the best program so far
  estimate: false     # true: print the estimate of rollouts, calls, tokens and dollars, then stop
  reply_tokens: 800   # the reply length per call the estimate assumes
  proposer: null      # a conf/model id for MIPRO's proposer and GEPA's reflection; null: the task model
  test: false         # afterwards, evaluate the compiled and the plain program on the test split (n, tiers, ids)
  plain_dir: null     # the plain program's test run folder; null: <run folder>/test_plain, in a sweep one per
                      # task, method, model and variant under the sweep folder (plain/...), shared by its jobs

hydra:
  run:
    dir: outputs/optimize/${task.name}/${method.name}/${optimizer.name}/${model.id}/${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: multirun/optimize/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.num}_${task.name}_${optimizer.name}_${model.id}
