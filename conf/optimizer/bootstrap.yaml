# dspy.BootstrapFewShot: keeps demonstrations from runs the validator accepts.
name: bootstrap
max_bootstrapped_demos: 2
max_labeled_demos: 0     # labelled demos would need gold programs; the validator judges outputs only
max_rounds: 1
compile: {}
