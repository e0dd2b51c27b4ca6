# dspy.GEPA: reflective instruction evolution; the validator's message is the textual feedback.
name: gepa
auto: light
