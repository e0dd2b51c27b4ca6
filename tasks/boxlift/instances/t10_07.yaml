task: boxlift
id: t10_07
tier: 10
seed: 1020258
reference: {answer: 'Step 1: [(386, [1, 6]), (373, [0, 3, 4]), (165, [2, 5])]

    Step 2: [(354, [4, 5, 6]), (353, [0, 2, 3]), (181, [1])]

    Step 3: [(333, [4, 5, 6]), (326, [0, 2, 3]), (156, [1])]

    Step 4: [(311, [2, 6]), (290, [0, 4]), (285, [1, 3, 5])]

    Step 5: [(274, [2, 4, 5]), (267, [1, 3]), (245, [0, 6])]

    Step 6: [(208, [2, 4]), (135, [6]), (135, [0]), (125, [3, 5]), (110, [1])]

    Step 7: [(82, [4]), (58, [3]), (57, [2]), (41, [5])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.09}
boxes: [208, 57, 326, 285, 274, 245, 58, 311, 333, 181, 373, 353, 135, 165, 41, 156, 135, 125, 354, 82,
  110, 386, 290, 267]
lifters: [191, 198, 123, 71, 119, 55, 188]
step_budget: 8
