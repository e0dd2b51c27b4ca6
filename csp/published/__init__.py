"""Reading the paper's released instance data (`dataset_gather`) as our tasks' `published` split.

One module per published format, each with `TASK`, `FOLDER` and `read(root, spec) -> Reading`;
`importer.import_published` drops duplicates, solves references and writes the instance files.
Ids name the source file; tiers are the spec tiers whose parameters the configuration matches:

| task        | source (under dataset_gather/)                      | id            | tier from                |
|-------------|-----------------------------------------------------|---------------|--------------------------|
| blocksworld | Blocksworld_dataset/7_3_3_4/blocksworld_task.txt    | pub_7_3_3_4   | blocks, initial stacks   |
| boxlift     | BoxLift_dataset/BoxLift_24_7/BoxLift4/BoxLift.json  | pub_24_7_4    | boxes, lifters           |
| boxnet      | BoxNet1_dataset/env_pg_state_2_3/pg_state5/...json  | pub_2_3_5     | rows, cols               |
| boxnet_v2   | BoxNet1_v2_dataset/question_samples_2_8_6.json      | pub_2_8_6     | rows, cols, box counts   |
| gridworld   | GridWorld1_dataset/gridworld_sample_5x5_3.json      | pub_5x5_3     | rows, cols, goals, obst. |

A BoxNet-v2 id names the first (cumulative) file that holds the sample. A configuration that
matches no spec tier gets tier 0.

`csp.published.paper` re-states the released checkers: the tasks' `paper` scoring.
"""
