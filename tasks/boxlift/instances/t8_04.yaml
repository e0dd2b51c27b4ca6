task: boxlift
id: t8_04
tier: 8
seed: 820255
reference: {answer: 'Step 1: [(280, [1, 2, 3]), (255, [0, 4]), (83, [5])]

    Step 2: [(235, [4, 5]), (230, [2, 3]), (179, [0, 1])]

    Step 3: [(227, [2, 3]), (203, [4, 5]), (176, [0, 1])]

    Step 4: [(199, [3, 4]), (194, [2, 5]), (173, [0, 1])]

    Step 5: [(165, [1, 4]), (159, [3, 5]), (50, [2]), (40, [0])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.042}
boxes: [159, 50, 280, 203, 194, 176, 230, 235, 199, 227, 255, 173, 83, 40, 165, 179]
lifters: [147, 46, 139, 95, 120, 121]
step_budget: 6
