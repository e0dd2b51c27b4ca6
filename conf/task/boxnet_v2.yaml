# Task boxnet_v2: spec and frozen instances in tasks/boxnet_v2.yaml and tasks/boxnet_v2/
name: boxnet_v2
