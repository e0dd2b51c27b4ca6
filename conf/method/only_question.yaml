# Only Question baseline: the question alone, one AnswerDirectly call; its answer field is the answer.
name: only_question
kind: only_question
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
