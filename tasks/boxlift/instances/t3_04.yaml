task: boxlift
id: t3_04
tier: 3
seed: 320255
reference: {answer: 'Step 1: [(293, [0, 1, 2]), (210, [3, 4])]

    Step 2: [(271, [0, 1, 2]), (177, [3, 4])]

    Step 3: [(251, [0, 1]), (173, [2, 3]), (117, [4])]

    Step 4: [(167, [0, 1]), (164, [2, 3]), (97, [4])]

    Step 5: [(160, [0, 1]), (150, [2, 3]), (78, [4])]

    Step 6: [(135, [0]), (35, [1]), (34, [2])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.02}
boxes: [167, 177, 135, 271, 251, 35, 150, 34, 117, 97, 78, 164, 210, 160, 293, 173]
lifters: [156, 100, 131, 86, 131]
step_budget: 6
