# Task pddl_ferry: spec in tasks/pddl_ferry.yaml, domain and frozen instances in tasks/pddl_ferry/
name: pddl_ferry
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
