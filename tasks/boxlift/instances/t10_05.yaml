task: boxlift
id: t10_05
tier: 10
seed: 1020256
reference: {answer: 'Step 1: [(370, [1, 3, 4]), (367, [0, 5, 6]), (168, [2])]

    Step 2: [(342, [2, 6]), (330, [1, 3, 5]), (267, [0, 4])]

    Step 3: [(316, [1, 3, 5]), (316, [4, 6]), (258, [0, 2])]

    Step 4: [(307, [1, 3, 5]), (304, [4, 6]), (251, [0, 2])]

    Step 5: [(205, [1, 3]), (177, [0, 5]), (127, [4]), (123, [6]), (112, [2])]

    Step 6: [(100, [1]), (84, [3]), (76, [5]), (55, [0]), (49, [4]), (48, [6]), (47, [2])]', cost: 6.0,
  lower_bound: 6.0, bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time
    LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.093}
boxes: [112, 304, 205, 267, 55, 316, 127, 47, 251, 100, 84, 307, 168, 76, 123, 316, 367, 330, 370, 177,
  49, 48, 258, 342]
lifters: [127, 118, 174, 96, 167, 124, 173]
step_budget: 7
