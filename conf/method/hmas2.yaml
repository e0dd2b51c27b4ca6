# HMAS-2: a central planner (ProposeStep) proposes each joint step from the task's legal actions (discrete
# tasks: the simulator's; path tasks: each robot's geometry-only skill library; Shape Formation: each box
# onto evenly spaced points along its outline at a fixed grid of phases; never a solver's); every robot
# acting in it reviews it (ReviewStep: "I Agree" or an objection); with objections the planner re-plans
# once. Syntactic check: actions copied exactly from the legal actions and apply_step passes, else the
# planner is told why and retried. Single-robot tasks skip the review.
name: hmas2
kind: hmas2
syntax_retries: 2       # extra proposals after a rejected one, per step
max_steps:              # executed steps per episode, per task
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
