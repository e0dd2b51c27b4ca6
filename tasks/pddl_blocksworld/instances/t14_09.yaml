task: pddl_blocksworld
id: t14_09
tier: 14
seed: 1420260
reference: {answer: '(move e d h)

    (move d s2 e)

    (move b f s2)

    (move d e b)

    (move e h d)

    (move h g e)

    (move g j h)

    (move j a g)

    (move a s3 s1)

    (move f k a)

    (move k c f)

    (move c i s3)

    (move j g k)

    (move g h c)

    (move i s4 h)

    (move j k i)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 4.102}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on d s2)\n    (on e d)\n\
  \    (clear e)\n    (on a s3)\n    (on j a)\n    (on g j)\n    (on h g)\n    (clear h)\n    (on i s4)\n\
  \    (on c i)\n    (on k c)\n    (on f k)\n    (on b f)\n    (clear b))\n  (:goal (and\n      (on a\
  \ s1)\n      (on f a)\n      (on k f)\n      (on b s2)\n      (on d b)\n      (on e d)\n      (on h\
  \ e)\n      (on i h)\n      (on j i)\n      (on c s3)\n      (on g c)\n      (clear s4))))\n"
objects: 15
