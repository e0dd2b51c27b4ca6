"""Shared motion planning of the continuous path tasks: models and rules, exact and sampling planners, bounds, skills, drawing."""
