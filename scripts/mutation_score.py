"""The score of one module's mutmut run, for scripts/mutation.sh.

usage: mutation_score.py MODULE WORKDIR EQUIVALENTS_MD [PATTERN...]

With PATTERNs (fnmatch, as `scripts/mutation.sh MODULE only PATTERN...` handed them to mutmut)
the score counts only the mutants whose names match them: the run checked no others.

After `scripts/mutation.sh MODULE survivors` the run has checked only the earlier survivors
(mutmut drops its other verdicts when the test selection changes), so the verdicts of
WORKDIR/results.before.txt stand for the mutants it did not check again: adding tests cannot
bring a killed mutant back.

Reads WORKDIR/results.txt (`mutmut results --all true`), leaves out the mutants that
EQUIVALENTS_MD lists as equivalent (a backquoted mutant name on a `- ` line under a heading
that says "equivalent"), and writes WORKDIR/score.txt, WORKDIR/survivors.txt (each surviving
mutant's diff) and the module's line of build/mutation/scores.txt. Exit status 0 when at least
90 % of the non-equivalent mutants are killed, 1 otherwise.
"""

import fnmatch
import re
import subprocess
import sys
from pathlib import Path

TARGET = 0.90
# A mutant counts as killed when a test failed on it or it ran past its time limit (a
# mutant that loops forever is caught too); "no tests" counts against the score.
KILLED = {"killed", "timeout", "segfault", "caught by type check"}
_RESULT = re.compile(r"^\s*(\S+__mutmut_\d+): (.+)$")
_NAME = re.compile(r"`([\w.]+__mutmut_\d+)`")


def equivalents(markdown: str) -> set[str]:
    """Mutant names listed under the equivalent-mutant headings of docs/testing.md."""
    found: set[str] = set()
    level = 0  # the level of the heading that opened the section, 0 outside it
    for line in markdown.splitlines():
        if line.startswith("#"):
            depth = len(line) - len(line.lstrip("#"))
            if level and depth <= level:
                level = 0
            if not level and "equivalent" in line.lower():
                level = depth
        elif level and line.lstrip().startswith("- "):
            found.update(_NAME.findall(line))
    return found


def results(text: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for line in text.splitlines():
        m = _RESULT.match(line)
        if m:
            out[m.group(1)] = m.group(2).strip()
    return out


# One process for all the diffs: `mutmut show` starts mutmut once per mutant, which takes
# seconds each. The module is mutmut's own (its `show` command calls it); should a later mutmut
# move it, the script falls back to `mutmut show`.
_DIFFS = """
import subprocess, sys
try:
    from mutmut.mutation.diff_apply import get_diff_for_mutant
except ImportError:
    get_diff_for_mutant = None
for name in sys.argv[2:]:
    try:
        text = get_diff_for_mutant(name)
    except Exception:
        text = subprocess.run([sys.argv[1], "show", name], capture_output=True, text=True).stdout
    print(f"# {name}")
    print(text.rstrip())
    print("\\f")
"""


def survivor_diffs(work: Path, survivors: list[str], status: dict[str, str]) -> list[str]:
    if not survivors:
        return []
    mutmut = str(Path(sys.executable).with_name("mutmut"))
    shown = subprocess.run(
        [sys.executable, "-c", _DIFFS, mutmut, *survivors],
        cwd=work, capture_output=True, text=True, check=False,
    )  # fmt: skip
    chunks = [c.strip() for c in shown.stdout.split("\f") if c.strip()]
    by_name = {c.splitlines()[0][2:]: c for c in chunks}
    return [
        by_name.get(name, f"# {name}").replace(f"# {name}", f"# {name}: {status[name]}", 1)
        for name in survivors
    ]


def main(argv: list[str]) -> int:
    module, work, md = argv[0], Path(argv[1]), Path(argv[2])
    status = results((work / "results.txt").read_text(encoding="utf-8"))
    before = work / "results.before.txt"
    if before.exists():
        earlier = results(before.read_text(encoding="utf-8"))
        status = {k: earlier.get(k, v) if v == "not checked" else v for k, v in status.items()}
        (work / "results.txt").write_text(
            "".join(f"    {k}: {v}\n" for k, v in status.items()), encoding="utf-8"
        )
    equivalent = equivalents(md.read_text(encoding="utf-8")) if md.exists() else set()
    patterns = argv[3:]
    if patterns:
        status = {k: v for k, v in status.items() if any(fnmatch.fnmatch(k, p) for p in patterns)}
    counted = {k: v for k, v in status.items() if k not in equivalent and v != "skipped"}
    killed = sum(1 for v in counted.values() if v in KILLED)
    survivors = sorted(k for k, v in counted.items() if v not in KILLED)
    total = len(counted)
    score = killed / total if total else 1.0
    n_equivalent = sum(1 for k in status if k in equivalent)
    # An edit renumbers mutants: a listed name that a test kills is no longer the mutant the
    # list meant, and its line in docs/testing.md needs checking.
    stale = sorted(k for k, v in status.items() if k in equivalent and v in KILLED)
    for name in stale:
        print(f"   listed as equivalent but killed (renumbered?): {name}")
    line = (
        f"{module}: {killed}/{total} killed = {100.0 * score:.1f} % "
        f"({n_equivalent} equivalent left out, {len(survivors)} surviving)"
    )
    (work / "score.txt").write_text(line + "\n", encoding="utf-8")
    diffs = survivor_diffs(work, survivors, counted)
    (work / "survivors.txt").write_text("\n\n".join(diffs) + "\n", encoding="utf-8")
    scores = work.parent / "scores.txt"
    kept = []
    if scores.exists():
        kept = [
            s
            for s in scores.read_text(encoding="utf-8").splitlines()
            if not s.startswith(module + ":")
        ]
    scores.write_text("\n".join([*kept, line]) + "\n", encoding="utf-8")
    print(line)
    print(f"   survivors: {work / 'survivors.txt'}")
    return 0 if score >= TARGET else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
