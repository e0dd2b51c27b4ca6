# dspy.MIPROv2: proposes instructions (with the task model as proposer) and demos, searched by the validator's score.
name: mipro
auto: light
max_bootstrapped_demos: 2
max_labeled_demos: 0
