"""`playbook edit`: serves on loopback, prints its URL, stops on Ctrl-C; bad files exit 1."""

import re
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from web.commands import edit

RUN = [sys.executable, "-c", "from playbook.cli import run; run()", "edit"]


def test_serves_on_loopback_prints_the_url_and_stops_on_ctrl_c(tmp_path):
    proc = subprocess.Popen(
        [*RUN, "--port", "0", "--no-live"],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        url = None
        deadline = time.monotonic() + 30
        lines = []
        while url is None and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            lines.append(line)
            m = re.search(r"open (http://[\d.]+:\d+/\?token=[\w-]+) in a browser", line)
            url = m.group(1) if m else None
        assert url is not None, "".join(lines)
        assert url.startswith("http://127.0.0.1:")
        # No FILE: the user's own copy of the shipped playbook, where they run it from.
        own = tmp_path / "my-playbook.yaml"
        assert any(f"{own} (made from the shipped nbites2008.yaml" in x for x in lines), lines
        assert (
            own.read_text().splitlines()[1:]
            == (edit.default_playbook().read_text().splitlines()[1:])
        )
        with urllib.request.urlopen(url, timeout=10) as page:
            assert page.status == 200 and b"<html" in page.read().lower()
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(url.split("?")[0], timeout=10)  # the page without its token
        assert refused.value.code == 403
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=15) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait(timeout=5)


def test_an_invalid_file_exits_1_with_located_problems(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: 1\nname: x\nfield: nowhere\n")
    assert edit.main([str(bad), "--port", "0"]) == 1
    err = capsys.readouterr().err
    assert re.search(rf"{re.escape(str(bad))}:\d+:\d+:", err)


def test_a_missing_file_exits_1(tmp_path, capsys):
    assert edit.main([str(tmp_path / "none.yaml"), "--port", "0"]) == 1
    assert "cannot open" in capsys.readouterr().err


def test_default_is_the_shipped_playbook_and_loopback():
    args = edit.parser().parse_args([])
    assert args.host == "127.0.0.1" and args.file is None
    assert edit.default_playbook().name == "nbites2008.yaml"


def test_no_file_makes_the_users_own_copy_once_and_never_touches_the_shipped_one(tmp_path):
    from playbook.io import load

    shipped = edit.default_playbook()
    before = shipped.read_bytes()
    path, made = edit.own_playbook(tmp_path)
    assert made and path == tmp_path / "my-playbook.yaml"
    # The copy's modeline names the schema by its full path; the rest is the shipped file.
    first = path.read_text().splitlines()[0]
    schema = first.split("$schema=", 1)[1]
    assert schema.startswith("/") and schema.endswith("playbook.schema.json")
    assert Path(schema).is_file()
    assert load(path) == load(shipped)
    path.write_text(path.read_text() + "# mine\n")
    again, made = edit.own_playbook(tmp_path)
    assert again == path and not made and path.read_text().endswith("# mine\n")
    assert shipped.read_bytes() == before


def test_the_users_copy_is_git_ignored():
    root = Path(__file__).resolve().parents[2]
    ignored = (root / ".gitignore").read_text().splitlines()
    assert "my-playbook.yaml" in ignored


def test_an_address_it_cannot_listen_on_exits_1_at_once(capsys):
    # 192.0.2.1 (TEST-NET-1) is never an address of this machine: binding fails, nothing is sent.
    assert edit.main(["--host", "192.0.2.1", "--port", "0"]) == 1
    assert "cannot serve on 192.0.2.1" in capsys.readouterr().err


def test_loopback_is_an_address_it_can_listen_on():
    assert edit.address_problem("127.0.0.1") is None
