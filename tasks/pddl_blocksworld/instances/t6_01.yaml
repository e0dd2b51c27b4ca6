task: pddl_blocksworld
id: t6_01
tier: 6
seed: 620252
reference: {answer: '(move d s2 c)

    (move a e s2)

    (move d c a)

    (move e f c)

    (move f s1 d)

    (move g b f)

    (move b s3 s1)

    (move e c s3)

    (move c s4 b)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.634}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (on e f)\n    (on a e)\n    (clear\
  \ a)\n    (on d s2)\n    (clear d)\n    (on b s3)\n    (on g b)\n    (clear g)\n    (on c s4)\n    (clear\
  \ c))\n  (:goal (and\n      (on b s1)\n      (on c b)\n      (on a s2)\n      (on d a)\n      (on f\
  \ d)\n      (on g f)\n      (on e s3)\n      (clear s4))))\n"
objects: 11
