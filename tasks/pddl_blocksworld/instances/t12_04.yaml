task: pddl_blocksworld
id: t12_04
tier: 12
seed: 1220255
reference: {answer: '(move d h i)

    (move g f h)

    (move f b g)

    (move e j f)

    (move j s1 e)

    (move b s2 s1)

    (move d i b)

    (move i a d)

    (move a s4 s2)

    (move j e i)

    (move e f a)

    (move f g e)

    (move g h f)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 4.699}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on j s1)\n    (on e j)\n    (clear e)\n \
  \   (on b s2)\n    (on f b)\n    (on g f)\n    (clear g)\n    (on c s3)\n    (on h c)\n    (on d h)\n\
  \    (clear d)\n    (on a s4)\n    (on i a)\n    (clear i))\n  (:goal (and\n      (on b s1)\n      (on\
  \ d b)\n      (on i d)\n      (on j i)\n      (on a s2)\n      (on e a)\n      (on f e)\n      (on g\
  \ f)\n      (on c s3)\n      (on h c)\n      (clear s4))))\n"
objects: 14
