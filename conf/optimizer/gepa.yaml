# dspy.GEPA: reflective instruction evolution; the validator's message is the textual feedback.
name: gepa
auto: light              # or null with max_metric_calls: N for a fixed budget
compile: {}
