task: pddl_blocksworld
id: t9_09
tier: 9
seed: 920260
reference: {answer: '(move a i c)

    (move i b a)

    (move h e i)

    (move b g e)

    (move g s2 h)

    (move b e s2)

    (move e s1 b)

    (move g h e)

    (move h i g)

    (move i a h)

    (move a c i)

    (move c f s1)

    (move f d c)

    (move d s3 f)

    (move a i s3)

    (move d f a)

    (move f c d)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 3.346}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on h e)\n    (clear h)\n    (on\
  \ g s2)\n    (on b g)\n    (on i b)\n    (on a i)\n    (clear a)\n    (on d s3)\n    (on f d)\n    (on\
  \ c f)\n    (clear c))\n  (:goal (and\n      (on c s1)\n      (on b s2)\n      (on e b)\n      (on g\
  \ e)\n      (on h g)\n      (on i h)\n      (on a s3)\n      (on d a)\n      (on f d))))\n"
objects: 12
