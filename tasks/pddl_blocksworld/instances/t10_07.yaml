task: pddl_blocksworld
id: t10_07
tier: 10
seed: 1020258
reference: {answer: '(move e h f)

    (move a d e)

    (move d i a)

    (move i g h)

    (move g b i)

    (move b c s3)

    (move c s2 b)

    (move d a c)

    (move a e s2)

    (move e f d)

    (move f s4 e)

    (move g i f)

    (move i h a)

    (move h s1 g)

    (move i a h)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 4.721}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on h s1)\n    (on e h)\n    (clear e)\n   \
  \ (on c s2)\n    (on b c)\n    (on g b)\n    (on i g)\n    (on d i)\n    (on a d)\n    (clear a)\n \
  \   (clear s3)\n    (on f s4)\n    (clear f))\n  (:goal (and\n      (clear s1)\n      (on a s2)\n  \
  \    (on b s3)\n      (on c b)\n      (on d c)\n      (on e d)\n      (on f e)\n      (on g f)\n   \
  \   (on h g)\n      (on i h)\n      (clear s4))))\n"
objects: 13
