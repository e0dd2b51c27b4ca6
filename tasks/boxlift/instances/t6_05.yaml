task: boxlift
id: t6_05
tier: 6
seed: 620256
reference: {answer: 'Step 1: [(97, [0, 3]), (89, [1, 2])]

    Step 2: [(61, [3]), (60, [2]), (56, [0, 1])]

    Step 3: [(51, [3]), (29, [0]), (20, [1])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'cp-sat (1 worker), feasibility per step count from the lifter-time LP bound',
  seconds: 0.002}
boxes: [61, 29, 97, 89, 56, 60, 20, 51]
lifters: [41, 42, 69, 63]
step_budget: 4
