task: pddl_blocksworld
id: t10_04
tier: 10
seed: 1020255
reference: {answer: '(move a e s3)

    (move i d e)

    (move b s1 i)

    (move d c b)

    (move c f a)

    (move d b c)

    (move f s2 s1)

    (move b i s2)

    (move i e f)

    (move e g b)

    (move g h d)

    (move i f e)

    (move h s4 f)

    (move i e h)', cost: 14.0, lower_bound: 14.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 3.153}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on f s2)\n  \
  \  (on c f)\n    (on d c)\n    (on i d)\n    (clear i)\n    (clear s3)\n    (on h s4)\n    (on g h)\n\
  \    (on e g)\n    (on a e)\n    (clear a))\n  (:goal (and\n      (on f s1)\n      (on h f)\n      (on\
  \ i h)\n      (on b s2)\n      (on e b)\n      (on a s3)\n      (on c a)\n      (on d c)\n      (on\
  \ g d)\n      (clear s4))))\n"
objects: 13
