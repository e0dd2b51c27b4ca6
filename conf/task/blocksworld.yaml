# Task blocksworld: spec and frozen instances in tasks/blocksworld.yaml and tasks/blocksworld/
name: blocksworld
