"""``playbook lola-emulator`` and ``playbook motion-loop`` from the command line."""

import json
import subprocess
import sys
import time

from playbook.cli import main


def test_motion_loop_walks_on_its_own_emulator(capsys):
    assert main(["motion-loop", "--emulate", "--walk", "0.2,0,0", "--seconds", "4", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["error"] is None and report["cycles"] > 100
    assert report["state"] == "walking" and report["odometry"][0] > 0.1


def test_emulator_and_motion_loop_as_two_processes(tmp_path):
    path = str(tmp_path / "robocup")
    server = subprocess.Popen(
        [sys.executable, "-c", "from playbook.cli import run; run()", "lola-emulator",
         "--socket", path, "--once"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 20
        while not (tmp_path / "robocup").exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        done = subprocess.run(
            [sys.executable, "-c", "from playbook.cli import run; run()", "motion-loop",
             "--socket", path, "--seconds", "1.5", "--sit"],
            capture_output=True, text=True, timeout=60,
        )  # fmt: skip
        out, _ = server.communicate(timeout=20)
    finally:
        server.kill()
    assert done.returncode == 0, done.stderr
    assert "cycles in" in done.stdout and "stopped" not in done.stdout
    assert server.returncode == 0 and "1 clients" in out
    assert not (tmp_path / "robocup").exists()  # the emulator cleaned up its socket


def test_no_lola_is_a_clear_error(tmp_path, capsys):
    assert main(["motion-loop", "--socket", str(tmp_path / "none"), "--seconds", "1"]) == 1
    assert "cannot connect to LoLA at" in capsys.readouterr().err


def test_bad_values_are_named(capsys):
    assert main(["motion-loop", "--walk", "fast"]) == 2
    assert "--walk must be 3 finite numbers" in capsys.readouterr().err
    assert main(["lola-emulator", "--seconds", "-1"]) == 2
    assert "--seconds must be > 0.0" in capsys.readouterr().err


def test_emulator_refuses_a_file_in_the_way(tmp_path, capsys):
    blocker = tmp_path / "robocup"
    blocker.write_text("keep me")
    assert main(["lola-emulator", "--socket", str(blocker), "--seconds", "0.1"]) == 1
    assert "exists and is not a socket" in capsys.readouterr().err
    assert blocker.read_text() == "keep me"


def test_emulator_with_nobody_to_serve_stops_on_time(tmp_path, capsys):
    assert main(["lola-emulator", "--socket", str(tmp_path / "r"), "--seconds", "0.2"]) == 0
    assert "0 clients" in capsys.readouterr().out
