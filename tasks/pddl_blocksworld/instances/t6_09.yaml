task: pddl_blocksworld
id: t6_09
tier: 6
seed: 620260
reference: {answer: '(move g s3 a)

    (move f c g)

    (move c b s3)

    (move b s2 c)

    (move e d s2)

    (move f g e)

    (move g a f)

    (move b c a)

    (move d s4 b)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.958}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (clear a)\n    (on b s2)\n    (on\
  \ c b)\n    (on f c)\n    (clear f)\n    (on g s3)\n    (clear g)\n    (on d s4)\n    (on e d)\n   \
  \ (clear e))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on d b)\n      (on e s2)\n    \
  \  (on f e)\n      (on g f)\n      (on c s3)\n      (clear s4))))\n"
objects: 11
