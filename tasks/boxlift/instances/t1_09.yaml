task: boxlift
id: t1_09
tier: 1
seed: 120260
reference: {answer: 'Step 1: [(98, [0, 1]), (80, [2])]

    Step 2: [(94, [0, 1]), (61, [2])]

    Step 3: [(51, [0]), (44, [1]), (44, [2])]

    Step 4: [(21, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true, solver: 'cp-sat
    (1 worker), feasibility per step count from the lifter-time LP bound', seconds: 0.004}
boxes: [98, 61, 21, 44, 94, 44, 51, 80]
lifters: [65, 51, 80]
step_budget: 4
