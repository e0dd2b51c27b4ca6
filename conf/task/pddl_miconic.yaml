# Task pddl_miconic: spec in tasks/pddl_miconic.yaml, domain and frozen instances in tasks/pddl_miconic/
name: pddl_miconic
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
