task: boxlift
id: t7_01
tier: 7
seed: 720252
reference: {answer: 'Step 1: [(183, [0, 1, 2]), (111, [3, 4])]

    Step 2: [(156, [0, 1, 2]), (105, [3, 4])]

    Step 3: [(154, [0, 1, 2]), (105, [3, 4])]

    Step 4: [(136, [0, 1]), (127, [2, 3]), (28, [4])]

    Step 5: [(126, [0, 1]), (85, [2]), (84, [3, 4])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.011}
boxes: [111, 127, 136, 105, 28, 126, 154, 105, 183, 156, 85, 84]
lifters: [30, 111, 98, 56, 67]
step_budget: 5
