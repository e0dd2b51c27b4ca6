# SayCan (K=5): one action at a time from the task's own candidates, never a solver's: discrete tasks
# the simulator's legal actions; path tasks each robot's geometry-only skill library (wait, moves to its
# goal region, to points offset from obstacle corners by radius + clearance, to a fixed lattice);
# Shape Formation each box onto evenly spaced points along its outline at a fixed grid of phases.
# Multi-robot steps are built action by action, closed by the pseudo-action `end step`. The LLM scores
# every candidate and only its own k most likely keep a likelihood; score = likelihood x feasibility
# (the simulator: illegal 0, back to a state already visited revisit_factor, else 1).
name: saycan
kind: saycan
k: 5
scoring: ranking        # ranking (RankActions; position r scores rank_decay**r) | logprobs (index-token
                        # probabilities; falls back to ranking when the provider returns none)
rank_decay: 0.25
revisit_factor: 0.5     # feasibility of a legal action that returns to a state this episode was already in
max_steps:              # joint steps per episode, per task
  default: 50
  blocksworld: 40
  boxlift: 20
  boxnet: 40
  boxnet_v2: 40
  gridworld: 60
  path_drones: 30
  path_racecars: 30
  shape_formation: 30
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
