task: boxlift
id: t5_07
tier: 5
seed: 520258
reference: {answer: 'Step 1: [(391, [0, 1, 2]), (295, [3, 4, 5])]

    Step 2: [(386, [0, 1, 2]), (281, [3, 4, 5])]

    Step 3: [(386, [0, 1, 2]), (241, [4, 5]), (93, [3])]

    Step 4: [(376, [0, 1, 2]), (231, [4, 5]), (56, [3])]

    Step 5: [(231, [0, 1]), (221, [2, 4]), (219, [3, 5])]

    Step 6: [(204, [0, 1]), (202, [2, 4]), (168, [5]), (51, [3])]

    Step 7: [(161, [0, 3]), (156, [1]), (126, [2]), (122, [5])]

    Step 8: [(102, [0, 4]), (102, [1]), (101, [2])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.025}
boxes: [221, 93, 241, 161, 102, 122, 391, 204, 219, 56, 51, 156, 231, 231, 386, 126, 376, 168, 295, 386,
  101, 102, 281, 202]
lifters: [69, 165, 166, 94, 73, 181]
step_budget: 9
