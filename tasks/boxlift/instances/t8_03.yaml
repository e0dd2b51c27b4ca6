task: boxlift
id: t8_03
tier: 8
seed: 820254
reference: {answer: 'Step 1: [(292, [1, 2, 5]), (208, [0, 3, 4])]

    Step 2: [(254, [3, 4, 5]), (250, [0, 1, 2])]

    Step 3: [(221, [0, 5]), (219, [2, 3, 4])]

    Step 4: [(202, [1, 2, 4]), (187, [3, 5]), (81, [0])]

    Step 5: [(183, [1, 5]), (174, [2, 3]), (79, [0])]

    Step 6: [(171, [4, 5]), (76, [3]), (73, [0]), (66, [2])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.035}
boxes: [66, 187, 292, 171, 73, 202, 219, 79, 76, 221, 208, 81, 254, 174, 183, 250]
lifters: [89, 57, 104, 77, 45, 134]
step_budget: 7
