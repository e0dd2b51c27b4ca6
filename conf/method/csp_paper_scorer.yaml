# Ablation: CSP with the published regex complexity formula in place of the syntax-tree scorer.
defaults:
  - csp
  - _self_
name: csp_paper_scorer
scorer: paper
