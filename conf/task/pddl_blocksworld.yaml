# Task pddl_blocksworld: spec in tasks/pddl_blocksworld.yaml, domain and frozen instances in tasks/pddl_blocksworld/
name: pddl_blocksworld
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
