"""csp inside inspect_ai (the `csp[inspect]` extra): its tasks as inspect tasks, its validators as scorers, its
methods as solvers and its oracle as the model `csp/oracle`.

inspect finds them through the package entry point `inspect_ai` (csp.integrations.inspect_ai.registry):
`inspect eval csp/benchmark -T task=gridworld -T n=20 --model csp/oracle`.
"""
