# Task pddl_hanoi: spec in tasks/pddl_hanoi.yaml, domain and frozen instances in tasks/pddl_hanoi/
name: pddl_hanoi
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
