# Ablation: CSP without the Symbolic Complexity Checker.
defaults:
  - csp
  - _self_
name: csp_no_complexity
use_complexity: false
