"""How the editor fares while a HELIOS formation is imported: how long the import takes, and
the longest wait for the editor's lock meanwhile (what an Undo or another tab's edit would
wait). A formation too large for a playbook is refused at once; a large one that fits is
converted and checked off the lock.

    .venv/bin/python benchmarks/editor_import.py [--samples 2000 6800]
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from web.commands.edit import default_playbook  # noqa: E402
from web.editor.files import import_helios  # noqa: E402
from web.editor.state import EditorState  # noqa: E402


def csv_formation(samples: int, players: int = 5) -> str:
    """The CSV form of a HELIOS formation: ball and player positions per sample row."""
    rows = [f"RoleNumber,{','.join(str(i) for i in range(1, players + 1))}", "SampleData"]
    for k in range(samples):
        bx, by = -50 + (k * 37 % 1000) / 10, -30 + (k * 53 % 600) / 10
        rows.append(",".join(f"{v:.4f}" for v in (bx, by, *(bx / 2 + i for i in range(players)),
                                                   *(by / 3 for _ in range(players)))))  # fmt: skip
    return "\n".join([*rows, "End", ""])


def measure(samples: int, folder: Path) -> str:
    path = folder / f"pb-{samples}.yaml"
    shutil.copy(default_playbook(), path)
    state = EditorState.open(path)
    text = csv_formation(samples)
    done = threading.Event()
    outcome: list[object] = []

    def run() -> None:
        start = time.perf_counter()
        ok = state.edit_off_lock("import", lambda d: import_helios(d, text, "f.conf", None))
        outcome.extend([ok, time.perf_counter() - start])
        done.set()

    worker = threading.Thread(target=run)
    worker.start()
    waits = [0.0]
    while not done.is_set():
        start = time.perf_counter()
        with state.lock:
            pass
        waits.append(time.perf_counter() - start)
        time.sleep(0.02)
    worker.join()
    ok, seconds = outcome
    what = "imported" if ok else f"refused ({state.message[:60]}...)"
    return (f"{samples} samples ({len(text) / 1e6:.2f} MB): {what} in {seconds:.2f} s; "
            f"longest lock wait meanwhile {max(waits) * 1000:.0f} ms")  # fmt: skip


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, nargs="+", default=[500, 2000, 6800])
    args = p.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for n in args.samples:
            print(measure(n, Path(folder)), flush=True)


if __name__ == "__main__":
    main()
