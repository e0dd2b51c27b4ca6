# dspy.MIPROv2: proposes instructions (with the task model as proposer) and demos, searched by the validator's score.
name: mipro
auto: light              # light | medium | heavy: 6 | 12 | 18 candidates; for CSP (3 predictors) 31 | 43 | 50
                         # trials, each over the dev set; or null and set compile.num_trials plus num_candidates
max_bootstrapped_demos: 2
max_labeled_demos: 0
compile: {}              # extra arguments of MIPROv2.compile, e.g. {num_trials: 4}
