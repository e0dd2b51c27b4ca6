task: pddl_blocksworld
id: t12_09
tier: 12
seed: 1220260
reference: {answer: '(move c d b)

    (move e s4 c)

    (move a h d)

    (move h j a)

    (move j f s4)

    (move f g e)

    (move g s3 f)

    (move h a g)

    (move a d s3)

    (move d i a)

    (move i s1 d)

    (move j s4 i)', cost: 12.0, lower_bound: 12.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.012}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (on d i)\n    (on c d)\n  \
  \  (clear c)\n    (on b s2)\n    (clear b)\n    (on g s3)\n    (on f g)\n    (on j f)\n    (on h j)\n\
  \    (on a h)\n    (clear a)\n    (on e s4)\n    (clear e))\n  (:goal (and\n      (clear s1)\n     \
  \ (on b s2)\n      (on c b)\n      (on e c)\n      (on f e)\n      (on g f)\n      (on h g)\n      (on\
  \ a s3)\n      (on d a)\n      (on i d)\n      (on j i)\n      (clear s4))))\n"
objects: 14
