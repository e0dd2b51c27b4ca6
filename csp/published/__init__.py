"""Reading the paper's released instance data (`dataset_gather`) as our tasks' `published` split.

One module per published format (blocksworld, boxlift, boxnet, boxnet_v2, gridworld), each with
`TASK`, `FOLDER` and `read(root, spec) -> Reading`; `importer` solves and writes the instances.
"""
