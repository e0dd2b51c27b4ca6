# Task path_racecars: spec and frozen instances in tasks/path_racecars.yaml and tasks/path_racecars/
name: path_racecars
