task: pddl_blocksworld
id: t12_05
tier: 12
seed: 1220256
reference: {answer: '(move g s2 h)

    (move d a s2)

    (move a i g)

    (move i j d)

    (move j s3 i)

    (move f c j)

    (move c b a)

    (move b s1 s3)

    (move c a b)

    (move a g s1)

    (move g h c)

    (move h e g)

    (move e s4 a)

    (move f j e)

    (move h g f)

    (move j i h)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 8.342}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (on c b)\n    (on f c)\n  \
  \  (clear f)\n    (on g s2)\n    (clear g)\n    (on j s3)\n    (on i j)\n    (on a i)\n    (on d a)\n\
  \    (clear d)\n    (on e s4)\n    (on h e)\n    (clear h))\n  (:goal (and\n      (on a s1)\n      (on\
  \ e a)\n      (on f e)\n      (on h f)\n      (on j h)\n      (on d s2)\n      (on i d)\n      (on b\
  \ s3)\n      (on c b)\n      (on g c)\n      (clear s4))))\n"
objects: 14
