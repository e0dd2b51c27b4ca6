# Task pddl_logistics: spec in tasks/pddl_logistics.yaml, domain and frozen instances in tasks/pddl_logistics/
name: pddl_logistics
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
