task: pddl_blocksworld
id: t12_07
tier: 12
seed: 1220258
reference: {answer: '(move e s3 i)

    (move d h s3)

    (move g s1 d)

    (move e i h)

    (move i f g)

    (move f c i)

    (move c b e)

    (move b s2 s1)

    (move c e b)

    (move e h c)

    (move f i e)

    (move h j f)

    (move i g h)

    (move j a g)

    (move a s4 s2)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with astar(ipdb()) (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 8.028}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on g s1)\n    (clear g)\n    (on b s2)\n\
  \    (on c b)\n    (on f c)\n    (on i f)\n    (clear i)\n    (on e s3)\n    (clear e)\n    (on a s4)\n\
  \    (on j a)\n    (on h j)\n    (on d h)\n    (clear d))\n  (:goal (and\n      (on b s1)\n      (on\
  \ c b)\n      (on e c)\n      (on f e)\n      (on h f)\n      (on i h)\n      (on a s2)\n      (on d\
  \ s3)\n      (on g d)\n      (on j g)\n      (clear s4))))\n"
objects: 14
