# Task boxlift: spec and frozen instances in tasks/boxlift.yaml and tasks/boxlift/
name: boxlift
