# Task boxnet: spec and frozen instances in tasks/boxnet.yaml and tasks/boxnet/
name: boxnet
