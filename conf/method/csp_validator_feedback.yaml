# UPPER BOUND, not a method: SteerLLM is given the task's own validator verdict instead of CheckLLM's.
# It shows how far better checking could take CSP; never report it beside the baselines as CSP.
defaults:
  - csp
  - _self_

name: csp_validator_feedback
checker: validator
