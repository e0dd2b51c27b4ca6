task: pddl_blocksworld
id: t10_00
tier: 10
seed: 1020251
reference: {answer: '(move i e h)

    (move e f i)

    (move f b e)

    (move b s2 f)

    (move a s1 s2)

    (move d g a)

    (move g s3 d)

    (move b f s3)

    (move f e b)

    (move g d f)

    (move e i s1)

    (move i h d)

    (move h c g)

    (move e s1 h)

    (move c s4 s1)

    (move e h c)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 5.459}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on b s2)\n  \
  \  (on f b)\n    (on e f)\n    (on i e)\n    (clear i)\n    (on g s3)\n    (on d g)\n    (clear d)\n\
  \    (on c s4)\n    (on h c)\n    (clear h))\n  (:goal (and\n      (on c s1)\n      (on e c)\n     \
  \ (on a s2)\n      (on d a)\n      (on i d)\n      (on b s3)\n      (on f b)\n      (on g f)\n     \
  \ (on h g)\n      (clear s4))))\n"
objects: 13
