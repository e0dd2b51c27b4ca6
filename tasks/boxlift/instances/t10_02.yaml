task: boxlift
id: t10_02
tier: 10
seed: 1020253
reference: {answer: 'Step 1: [(374, [1, 2, 6]), (367, [0, 4]), (173, [3, 5])]

    Step 2: [(348, [0, 2, 3]), (313, [1, 6]), (259, [4, 5])]

    Step 3: [(302, [1, 2, 3]), (282, [0, 6]), (252, [4, 5])]

    Step 4: [(200, [1, 2]), (189, [3, 6]), (185, [4]), (168, [0]), (90, [5])]

    Step 5: [(166, [2, 3]), (159, [6]), (156, [0]), (118, [1]), (105, [4]), (83, [5])]

    Step 6: [(102, [1]), (96, [2, 3]), (48, [5]), (43, [6])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.165}
boxes: [102, 166, 302, 168, 367, 348, 374, 105, 118, 48, 173, 259, 252, 83, 313, 43, 185, 96, 282, 90,
  156, 189, 159, 200]
lifters: [180, 153, 83, 86, 187, 94, 174]
step_budget: 7
