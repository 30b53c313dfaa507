"""How long `playbook validate` takes on each malformed file of the test corpus (and the
shipped playbooks). The issue asks for each malformed file to be refused within a second.

    .venv/bin/python benchmarks/validate_corpus.py
"""

from __future__ import annotations

import contextlib
import io
import time
from pathlib import Path

from playbook.commands.validate import main

ROOT = Path(__file__).resolve().parents[1]


def timed(path: Path) -> tuple[float, int]:
    start = time.perf_counter()
    with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
        status = main([str(path)])
    return time.perf_counter() - start, status


def report(title: str, files: list[Path], want_status: int) -> None:
    times = []
    for f in files:
        seconds, status = timed(f)
        if status != want_status:
            raise SystemExit(f"{f}: exit status {status}, expected {want_status}")
        times.append((seconds, f.name))
    times.sort(reverse=True)
    total = sum(t for t, _ in times)
    print(
        f"{title}: {len(times)} files, total {total:.3f} s, mean {total / len(times):.3f} s, "
        f"worst {times[0][0]:.3f} s ({times[0][1]})"
    )


if __name__ == "__main__":
    report("malformed corpus", sorted((ROOT / "tests/playbook/io/malformed").glob("*.yaml")), 1)
    report("shipped playbooks", sorted((ROOT / "strategies").glob("*.yaml")), 0)
