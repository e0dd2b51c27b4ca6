# Task shape_formation: spec and frozen instances in tasks/shape_formation.yaml and tasks/shape_formation/
name: shape_formation
