task: pddl_blocksworld
id: t12_02
tier: 12
seed: 1220253
reference: {answer: '(move d b h)

    (move b s4 d)

    (move j g s4)

    (move e i g)

    (move i f j)

    (move f s2 i)

    (move b d s2)

    (move e g b)

    (move g s3 e)

    (move d h f)

    (move h c g)

    (move c a d)

    (move a s1 s3)

    (move c d a)

    (move d f c)

    (move f i s1)

    (move i j h)

    (move j s4 i)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 27.641}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on c a)\n    (on h c)\n  \
  \  (clear h)\n    (on f s2)\n    (on i f)\n    (on e i)\n    (clear e)\n    (on g s3)\n    (on j g)\n\
  \    (clear j)\n    (on b s4)\n    (on d b)\n    (clear d))\n  (:goal (and\n      (on f s1)\n      (on\
  \ b s2)\n      (on e b)\n      (on g e)\n      (on h g)\n      (on i h)\n      (on j i)\n      (on a\
  \ s3)\n      (on c a)\n      (on d c)\n      (clear s4))))\n"
objects: 14
