task: boxlift
id: t7_03
tier: 7
seed: 720254
reference: {answer: 'Step 1: [(189, [1, 2, 4]), (144, [0, 3])]

    Step 2: [(144, [0, 2]), (144, [3, 4]), (20, [1])]

    Step 3: [(123, [1, 3]), (111, [0, 2]), (82, [4])]

    Step 4: [(79, [2]), (78, [4]), (54, [0]), (44, [3])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.011}
boxes: [144, 123, 20, 189, 44, 82, 144, 144, 79, 54, 111, 78]
lifters: [63, 36, 81, 105, 83]
step_budget: 5
