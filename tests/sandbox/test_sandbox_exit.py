"""A program ends in the sandbox as it would under plain Python: its output, its exit status, its threads,
atexit handlers, finalisers of its globals and unflushed files, although the interpreter is not torn down."""

from __future__ import annotations

import subprocess
import sys

import pytest

from csp.sandbox import run

ENDINGS = {
    "output without a newline": "import sys; sys.stdout.write('partial')",
    "exit with a number": "import sys; print('x'); sys.exit(3)",
    "exit with a message": "import sys; sys.exit('bye')",
    "bare SystemExit": "raise SystemExit",
    "exit with a negative number": "import sys; sys.exit(-1)",
    "exit beyond a byte": "import sys; sys.exit(300)",
    "atexit handler": "import atexit; atexit.register(lambda: print('at exit'))\nprint('main')",
    "atexit handler that exits": "import atexit, sys; atexit.register(lambda: sys.exit(5))\nprint('main')",
    "non-daemon thread": ("import threading, time\ndef late():\n    time.sleep(0.2); print('thread done')\n"
                          "threading.Thread(target=late).start()\nprint('main done')"),
    "stdout wrapped by the program": ("import sys\nclass Loud:\n    def __init__(self, w): self.w = w\n"
                                      "    def write(self, x): return self.w.write(x.upper())\n"
                                      "    def flush(self): self.w.flush()\nsys.stdout = Loud(sys.stdout)\n"
                                      "print('shout', end='')"),
    "stdout closed by the program": "import sys; print('x'); sys.stdout.close()",
    "unflushed file on stdout's descriptor": "import os; f = os.fdopen(os.dup(1), 'w'); f.write('via dup')",
    "stderr without a newline": "import sys; sys.stderr.write('err no newline')",
    "finaliser of a global": "class Noisy:\n    def __del__(self): print('finalised')\nkept = Noisy()\nprint('main')",
}


@pytest.mark.parametrize("code", ENDINGS.values(), ids=ENDINGS.keys())
def test_a_program_ends_as_under_plain_python(code, tmp_path):
    plain = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    boxed = run(code)
    assert (boxed.stdout, boxed.exit_code) == (plain.stdout, plain.returncode)
    assert boxed.stderr.splitlines()[-1:] == plain.stderr.splitlines()[-1:]  # tracebacks show main.py's lines

