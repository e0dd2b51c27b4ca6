task: pddl_blocksworld
id: t11_06
tier: 11
seed: 1120257
reference: {answer: '(move g d f)

    (move j e d)

    (move e a j)

    (move a h e)

    (move h i g)

    (move i s1 h)

    (move a e s1)

    (move e j a)

    (move j d i)

    (move e a j)

    (move d b e)

    (move b s3 a)

    (move d e b)

    (move e j d)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.656}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on i s1)\n    (on h i)\n    (on a h)\n    (on\
  \ e a)\n    (on j e)\n    (clear j)\n    (on c s2)\n    (on f c)\n    (clear f)\n    (on b s3)\n   \
  \ (on d b)\n    (on g d)\n    (clear g))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on\
  \ d b)\n      (on e d)\n      (on c s2)\n      (on f c)\n      (on g f)\n      (on h g)\n      (on i\
  \ h)\n      (on j i)\n      (clear s3))))\n"
objects: 13
