task: pddl_blocksworld
id: t12_01
tier: 12
seed: 1220252
reference: {answer: '(move a b e)

    (move i h b)

    (move h s2 i)

    (move d g s2)

    (move g j h)

    (move a e g)

    (move e f d)

    (move f c e)

    (move j s1 f)

    (move a g s1)

    (move c s3 a)

    (move g h c)

    (move h i g)

    (move i b h)

    (move b s4 s3)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with astar(ipdb()) (admissible)
    completed: the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 9.165}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on j s1)\n    (on g j)\n    (on d g)\n  \
  \  (clear d)\n    (on h s2)\n    (on i h)\n    (clear i)\n    (on c s3)\n    (on f c)\n    (on e f)\n\
  \    (clear e)\n    (on b s4)\n    (on a b)\n    (clear a))\n  (:goal (and\n      (on a s1)\n      (on\
  \ c a)\n      (on g c)\n      (on h g)\n      (on i h)\n      (on d s2)\n      (on e d)\n      (on f\
  \ e)\n      (on j f)\n      (on b s3)\n      (clear s4))))\n"
objects: 14
