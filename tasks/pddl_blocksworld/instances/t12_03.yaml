task: pddl_blocksworld
id: t12_03
tier: 12
seed: 1220254
reference: {answer: '(move j a d)

    (move a h s2)

    (move c b a)

    (move h e c)

    (move b i j)

    (move i f h)

    (move e s3 f)

    (move b j s3)

    (move j d i)

    (move d g b)

    (move e f d)

    (move g s4 e)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.918}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (on i f)\n    (on b i)\n  \
  \  (on c b)\n    (clear c)\n    (clear s2)\n    (on e s3)\n    (on h e)\n    (on a h)\n    (on j a)\n\
  \    (clear j)\n    (on g s4)\n    (on d g)\n    (clear d))\n  (:goal (and\n      (on f s1)\n      (on\
  \ a s2)\n      (on c a)\n      (on h c)\n      (on i h)\n      (on j i)\n      (on b s3)\n      (on\
  \ d b)\n      (on e d)\n      (on g e)\n      (clear s4))))\n"
objects: 14
