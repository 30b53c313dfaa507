"""The malformed corpus: each file's first line says where and what its error is,
``# expect: LINE:COL: substring of the message``, and ``playbook validate`` must report
exactly that, with exit status 1 and no traceback."""

from pathlib import Path

import pytest

from playbook.commands import validate
from playbook.io import PlaybookError, load

MALFORMED = sorted((Path(__file__).parent / "malformed").glob("*.yaml"))


def expectation(path: Path) -> tuple[int, int, str]:
    first = path.read_bytes().split(b"\n", 1)[0].decode("ascii")
    assert first.startswith("# expect: "), f"{path.name}: no '# expect:' header"
    where, substring = first.removeprefix("# expect: ").split(": ", 1)
    line, col = where.split(":")
    return int(line), int(col), substring


def test_the_corpus_is_large_enough():
    assert len(MALFORMED) >= 25


@pytest.mark.parametrize("path", MALFORMED, ids=lambda p: p.stem)
def test_validate_reports_the_expected_problem_at_its_place(path, capsys):
    line, col, substring = expectation(path)
    assert validate.main([str(path)]) == 1
    out, err = capsys.readouterr()
    assert out == ""
    assert "Traceback" not in err
    here = [e for e in err.splitlines() if e.startswith(f"{path}:{line}:{col}: ")]
    assert any(substring in e for e in here), err


@pytest.mark.parametrize("path", MALFORMED, ids=lambda p: p.stem)
def test_load_raises_located_problems(path):
    with pytest.raises(PlaybookError) as info:
        load(path)
    problems = info.value.problems
    assert problems
    for p in problems:
        assert p.file == str(path)
        assert p.line >= 1 and p.column >= 1
    assert [(p.line, p.column) for p in problems] == sorted((p.line, p.column) for p in problems)
