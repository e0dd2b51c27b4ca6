# SLURM sweeps through hydra-submitit-launcher (pip install hydra-submitit-launcher): one SLURM job
# per run of the sweep, each evaluating its instances on runner.concurrency threads.
#   python -m csp -m hydra/launcher=slurm experiment=paper_table1 hydra.launcher.partition=NAME
# Results land in hydra.sweep.dir as with the basic launcher; re-submitting the same sweep with
# the same hydra.sweep.dir resumes every run. API keys reach the jobs through the environment.
defaults:
  - submitit_slurm
  - _self_

timeout_min: 1440        # a 140-instance run with a hosted model fits in a day
cpus_per_task: 4         # sandboxed programs run on these cores
mem_gb: 8
nodes: 1
tasks_per_node: 1
partition: null          # set for your cluster, e.g. hydra.launcher.partition=cpu
array_parallelism: 32    # jobs of the array running at once (mind the provider's rate limit)
submitit_folder: ${hydra.sweep.dir}/.submitit/%j
