# Ablation: CSP without CheckLLM (SteerLLM sees "no checker" in place of a verdict).
defaults:
  - csp
  - _self_
name: csp_no_checker
use_checker: false
