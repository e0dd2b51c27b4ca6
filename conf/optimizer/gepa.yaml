# dspy.GEPA: reflective instruction evolution; the validator's message is the textual feedback.
name: gepa
auto: light              # or null with max_metric_calls: N for a fixed budget (README: what the presets mean)
perfect_score: 1.0       # the validator's verdict scores 1 for a valid plan
skip_perfect_score: true # no reflection on a minibatch that is already perfect (GEPA's own rule)
stop_on_perfect_train: true  # and stop once a candidate is perfect on every train instance (csp's rule)
compile: {}
