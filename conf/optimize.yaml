# python -m csp.optimize +task=<task> model=<model> [method=csp] optimizer=bootstrap|mipro|gepa
defaults:
  - config
  - optimizer: bootstrap
  - _self_

train_per_tier: 2     # train instances per tier (split train: seeds of its own, never a test instance)
dev_per_tier: 1       # dev instances per tier, to measure before and after

hydra:
  run:
    dir: outputs/optimize/${task.name}/${method.name}/${optimizer.name}/${model.id}/${now:%Y-%m-%d_%H-%M-%S}
