task: pddl_blocksworld
id: t10_05
tier: 10
seed: 1020256
reference: {answer: '(move e s2 a)

    (move f d c)

    (move d b e)

    (move b g s2)

    (move d e b)

    (move e a d)

    (move a h f)

    (move h s3 e)

    (move a f s3)

    (move g i a)

    (move i s1 h)

    (move f c s1)

    (move g a f)

    (move c s4 a)

    (move g f c)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 8.955}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (on g i)\n    (on b g)\n    (on\
  \ d b)\n    (on f d)\n    (clear f)\n    (on e s2)\n    (clear e)\n    (on h s3)\n    (on a h)\n   \
  \ (clear a)\n    (on c s4)\n    (clear c))\n  (:goal (and\n      (on f s1)\n      (on b s2)\n      (on\
  \ d b)\n      (on e d)\n      (on h e)\n      (on i h)\n      (on a s3)\n      (on c a)\n      (on g\
  \ c)\n      (clear s4))))\n"
objects: 13
