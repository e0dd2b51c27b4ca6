# Only Question baseline: the question alone, one AnswerDirectly call; its answer field is the answer.
name: only_question
kind: only_question
program: null
