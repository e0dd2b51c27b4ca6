task: boxlift
id: t2_02
tier: 2
seed: 220253
reference: {answer: 'Step 1: [(198, [0, 1, 2]), (20, [3])]

    Step 2: [(195, [0, 1, 2])]

    Step 3: [(183, [0, 1, 2])]

    Step 4: [(164, [0, 1, 2])]

    Step 5: [(119, [0, 1]), (107, [2, 3])]

    Step 6: [(118, [0, 1]), (85, [2, 3])]

    Step 7: [(65, [0]), (53, [1]), (42, [2])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.003}
boxes: [53, 198, 164, 20, 183, 42, 118, 85, 65, 107, 195, 119]
lifters: [66, 72, 74, 33]
step_budget: 7
