task: pddl_blocksworld
id: t3_05
tier: 3
seed: 320256
reference: {answer: '(move a e s2)

    (move f b e)

    (move b d a)

    (move f e d)

    (move e c f)

    (move c s3 b)

    (move e f c)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.687}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on b d)\n    (on f b)\n    (clear f)\n\
  \    (clear s2)\n    (on c s3)\n    (on e c)\n    (on a e)\n    (clear a))\n  (:goal (and\n      (on\
  \ d s1)\n      (on f d)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on e c)\n      (clear\
  \ s3))))\n"
objects: 9
