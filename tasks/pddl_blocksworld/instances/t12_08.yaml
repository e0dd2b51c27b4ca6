task: pddl_blocksworld
id: t12_08
tier: 12
seed: 1220259
reference: {answer: '(move f e i)

    (move d j f)

    (move e s2 d)

    (move a b s2)

    (move b h a)

    (move j c h)

    (move c s1 b)

    (move e d s1)

    (move d f c)

    (move f i d)

    (move j h f)

    (move h s3 e)

    (move i g h)

    (move g s4 s3)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 5.386}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on j c)\n    (on d j)\n  \
  \  (clear d)\n    (on e s2)\n    (on f e)\n    (clear f)\n    (on h s3)\n    (on b h)\n    (on a b)\n\
  \    (clear a)\n    (on g s4)\n    (on i g)\n    (clear i))\n  (:goal (and\n      (on e s1)\n      (on\
  \ h e)\n      (on i h)\n      (on a s2)\n      (on b a)\n      (on c b)\n      (on d c)\n      (on f\
  \ d)\n      (on j f)\n      (on g s3)\n      (clear s4))))\n"
objects: 14
