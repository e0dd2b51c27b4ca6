# SayCan (K=5): one action at a time from the task's legal_actions (motion tasks: visibility-graph
# vertices seen, the nearest goal point, or a wait); multi-robot steps are built action by action,
# closed by the pseudo-action `end step`. When more than k actions remain, the k with the lowest
# distance_to_goal after the action alone are kept. Score = LLM likelihood x feasibility.
name: saycan
kind: saycan
k: 5
scoring: ranking        # ranking (RankActions; position r scores rank_decay**r) | logprobs (index-token
                        # probabilities; falls back to ranking when the provider returns none)
rank_decay: 0.25
regress_factor: 0.5     # feasibility of a legal action that increases distance_to_goal (illegal: 0, else 1)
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
program: null
