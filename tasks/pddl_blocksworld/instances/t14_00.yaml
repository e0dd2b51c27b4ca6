task: pddl_blocksworld
id: t14_00
tier: 14
seed: 1420251
reference: {answer: '(move k h i)

    (move h b k)

    (move b s4 e)

    (move j c s4)

    (move c s1 j)

    (move b e s1)

    (move e a b)

    (move a f c)

    (move f g e)

    (move h k a)

    (move k i g)

    (move i s3 f)

    (move k g i)

    (move g d s3)

    (move h a g)

    (move d s2 h)

    (move a c s2)

    (move c j a)

    (move d h c)

    (move j s4 h)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 76.826}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on c s1)\n    (on j c)\n    (clear j)\n\
  \    (on d s2)\n    (on g d)\n    (on f g)\n    (on a f)\n    (on e a)\n    (clear e)\n    (on i s3)\n\
  \    (clear i)\n    (on b s4)\n    (on h b)\n    (on k h)\n    (clear k))\n  (:goal (and\n      (on\
  \ b s1)\n      (on e b)\n      (on f e)\n      (on i f)\n      (on k i)\n      (on a s2)\n      (on\
  \ c a)\n      (on d c)\n      (on g s3)\n      (on h g)\n      (on j h)\n      (clear s4))))\n"
objects: 15
