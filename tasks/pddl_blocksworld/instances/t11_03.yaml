task: pddl_blocksworld
id: t11_03
tier: 11
seed: 1120254
reference: {answer: '(move i f g)

    (move h d f)

    (move i g h)

    (move g j d)

    (move j a i)

    (move g d j)

    (move d s1 g)

    (move a c s1)

    (move d g a)

    (move g j d)

    (move c e g)

    (move e b j)

    (move c g b)

    (move e j c)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.702}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on h d)\n    (clear h)\n    (on\
  \ f s2)\n    (on i f)\n    (clear i)\n    (on b s3)\n    (on e b)\n    (on c e)\n    (on a c)\n    (on\
  \ j a)\n    (on g j)\n    (clear g))\n  (:goal (and\n      (on a s1)\n      (on d a)\n      (on g d)\n\
  \      (on f s2)\n      (on h f)\n      (on i h)\n      (on j i)\n      (on b s3)\n      (on c b)\n\
  \      (on e c))))\n"
objects: 13
