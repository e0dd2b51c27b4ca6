# dspy.GEPA: reflective instruction evolution; the validator's message is the textual feedback.
name: gepa
auto: light              # light | medium | heavy: a budget of metric calls (rollouts); for CSP with V dev instances
                         # 1,115 + 8V | 1,565 + 10V | 1,840 + 12V (README); or null with max_metric_calls: N
perfect_score: 1.0       # the validator's verdict scores 1 for a valid plan
skip_perfect_score: true # no reflection on a minibatch that is already perfect (GEPA's own rule)
stop_on_perfect_train: true  # and stop once a candidate is perfect on every train instance (csp's rule)
compile: {}
