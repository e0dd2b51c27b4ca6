# Task pddl_gripper: spec in tasks/pddl_gripper.yaml, domain and frozen instances in tasks/pddl_gripper/
name: pddl_gripper
pddl_in_prompt: false  # true appends the raw domain and problem PDDL to the prompt
