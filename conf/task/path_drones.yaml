# Task path_drones: spec and frozen instances in tasks/path_drones.yaml and tasks/path_drones/
name: path_drones
