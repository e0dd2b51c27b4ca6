# CSP with the planning toolkit: TaskLLM is told csp_toolkit's API and its programs may import it;
# CheckLLM and SteerLLM are those of csp.
name: csp_toolkit
kind: csp_toolkit      # csp/methods/csp_toolkit.py
max_rounds: 3          # 1 round is the Code Answer baseline
use_checker: true
use_complexity: true
scorer: ast            # ast (syntax tree) | paper (the published regex formula)
timeout_s: 50          # per program, the paper's limit
checker_attempts: 3
memory_mb: 4096
history: append        # append: each role's rounds are one conversation (earlier requests are cacheable prefixes) | latest: each request stands alone
program: null          # path of a compiled (optimised) program to load
allow_oracle_program: false   # true: load a program compiled with the oracle into a run of real models
