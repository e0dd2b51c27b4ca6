# Task gridworld: spec and frozen instances in tasks/gridworld.yaml and tasks/gridworld/
name: gridworld
