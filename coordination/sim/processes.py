"""Child processes of a match of agent processes, started by command line (the simulator
never imports the agent): the project's GameController driven on simulated time, and the
agents. Every one is ended with the match, whatever happens."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: How a child runs a ``playbook`` subcommand: this interpreter, the installed CLI.
PLAYBOOK = (sys.executable, "-c", "from playbook.cli import run; run()")
STDERR_TAIL_LINES = 20


class Child:
    """One child process, its stderr kept in a file so that a crash can be reported."""

    def __init__(self, name: str, argv: list[str], *, stdin=None, stdout=None) -> None:
        self.name = name
        self._err = tempfile.NamedTemporaryFile(prefix="nbplaybook-", suffix=".err", delete=False)
        self.proc = subprocess.Popen(
            argv, stdin=stdin, stdout=stdout if stdout is not None else subprocess.DEVNULL,
            stderr=self._err, text=stdin is not None or stdout is not None, bufsize=1,
        )  # fmt: skip

    @property
    def pid(self) -> int:
        return self.proc.pid

    def alive(self) -> bool:
        return self.proc.poll() is None

    def stderr_tail(self, lines: int = STDERR_TAIL_LINES) -> str:
        self._err.flush()
        text = Path(self._err.name).read_text(encoding="utf-8", errors="replace")
        return "\n".join(text.splitlines()[-lines:])

    def end(self, grace_s: float = 5.0) -> None:
        """Wait up to ``grace_s`` for the child to leave by itself, then terminate, then kill."""
        p = self.proc
        deadline = time.monotonic() + grace_s
        while p.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(2.0)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(5.0)
        for stream in (p.stdin, p.stdout):
            if stream is not None:
                try:
                    stream.close()
                except OSError:
                    pass

    def remove_log(self) -> None:
        self._err.close()
        Path(self._err.name).unlink(missing_ok=True)


class DrivenGameController:
    """``playbook gamecontroller --driven``: one line in, one answer out."""

    def __init__(self, args: list[str], timeout_s: float) -> None:
        self.child = Child("gamecontroller", [*PLAYBOOK, "gamecontroller", "--driven", *args],
                           stdin=subprocess.PIPE, stdout=subprocess.PIPE)  # fmt: skip
        self.timeout_s = timeout_s
        first = self._line()
        if not first.startswith("listening "):
            raise RuntimeError(f"the GameController did not start: {first!r}\n"
                               f"{self.child.stderr_tail()}")  # fmt: skip
        self.team_ports = {
            int(t): int(p) for t, p in (w.split(":") for w in first.split()[1:])
        }  # fmt: skip
        self.sent = 0

    def _line(self) -> str:
        out = self.child.proc.stdout
        assert out is not None
        line = out.readline()
        if not line:
            raise RuntimeError(f"the GameController ended: {self.child.stderr_tail()}")
        return line.strip()

    def ask(self, line: str) -> str:
        """Send one line; the answer (``ok ...``); RuntimeError on ``error ...``."""
        inp = self.child.proc.stdin
        assert inp is not None
        inp.write(line + "\n")
        inp.flush()
        answer = self._line()
        if answer.startswith("error"):
            raise RuntimeError(f"GameController refused {line!r}: {answer}")
        words = answer.split()
        if len(words) > 1:
            self.sent = int(words[1])
        return answer

    def close(self) -> None:
        if self.child.alive():
            try:
                inp = self.child.proc.stdin
                assert inp is not None
                inp.write("quit\n")
                inp.flush()
            except (OSError, ValueError):
                pass
        self.child.end()
        self.child.remove_log()
