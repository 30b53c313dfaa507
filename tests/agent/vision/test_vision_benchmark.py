"""benchmarks/vision.py writes the issue's keys, with figures in range, the same for a seed."""

import importlib.util
import json
import math
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
KEYS = ("ball_recall", "ball_precision", "ball_distance_error_median", "ball_distance_error_p90",
        "post_side_accuracy", "corner_id_accuracy", "ms_per_frame_median")  # fmt: skip


def _bench():
    spec = importlib.util.spec_from_file_location("vision_bench", ROOT / "benchmarks" / "vision.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_benchmark_writes_the_issue_keys(tmp_path, capsys):
    bench = _bench()
    out = tmp_path / "v.json"
    assert (
        bench.main(
            [
                "--seed",
                "3",
                "--frames",
                "4",
                "--width",
                "320",
                "--height",
                "240",
                "--json",
                str(out),
            ]
        )
        == 0
    )
    figures = json.loads(out.read_text())
    printed = capsys.readouterr().out
    for key in KEYS:
        assert key in figures and key in printed
    for key in ("ball_recall", "ball_precision"):
        assert figures[key] is None or 0.0 <= figures[key] <= 1.0
    assert figures["ms_per_frame_median"] > 0
    again = bench.evaluate(3, 4, 320, 240)
    for key in KEYS[:-1]:  # all but the time repeat exactly (NaN when nothing to measure)
        a, b = again[key], figures[key]
        assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
