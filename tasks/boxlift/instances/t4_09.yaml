task: boxlift
id: t4_09
tier: 4
seed: 420260
reference: {answer: 'Step 1: [(328, [1, 3, 5]), (328, [0, 2, 4])]

    Step 2: [(317, [1, 3, 5]), (275, [0, 2, 4])]

    Step 3: [(262, [1, 2, 3]), (255, [0, 4]), (150, [5])]

    Step 4: [(229, [0, 2]), (224, [1, 4]), (199, [3, 5])]

    Step 5: [(222, [2, 4]), (220, [0, 1]), (191, [3, 5])]

    Step 6: [(176, [3, 4]), (175, [1, 2]), (103, [0]), (85, [5])]

    Step 7: [(82, [2]), (77, [1]), (70, [4])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.019}
boxes: [262, 328, 229, 175, 220, 176, 317, 191, 77, 150, 103, 222, 70, 85, 82, 255, 328, 199, 224, 275]
lifters: [132, 114, 98, 57, 125, 161]
step_budget: 8
