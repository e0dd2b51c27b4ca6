# Task boxnet3d: spec and frozen instances in tasks/boxnet3d.yaml and tasks/boxnet3d/
name: boxnet3d
