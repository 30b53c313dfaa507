"""results.csv: rows survive a torn write, read back exactly, and resume knows what is done."""

import pytest

from coordination.sim.sweep.adapter import METRICS, Outcome
from coordination.sim.sweep.points import Point
from coordination.sim.sweep.spec import PARAMETERS
from coordination.sim.sweep.store import (
    COLUMNS,
    RESULTS,
    Failure,
    ResultsFile,
    StoreError,
    read_rows,
    row_for,
    typed,
    write_failures,
)


def point(i: int) -> Point:
    return Point(f"id{i:02d}", "tiny", "/x/tiny.yaml", (("epsilon", 0.1 * i),), i, 10 + i, 0.25)


def outcome(i: int) -> Outcome:
    eff = tuple((k, {"decider": "seed", "budget": None}.get(k, 0.1 * i)) for k in PARAMETERS)
    met = tuple((k, i if k.startswith("messages") else 1.0 / (i + 3)) for k in METRICS)
    return Outcome(f"id{i:02d}", eff, met, 0.5)


def test_rows_round_trip_exactly(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        store.append(row_for(point(1), outcome(1)))
    rows, _ = read_rows(tmp_path / RESULTS)
    r = typed(rows[0])
    assert r["epsilon"] == 0.1 * 1 and r["one_chaser"] == 1.0 / 4  # repr round-trips floats
    assert r["budget"] is None and r["decider"] == "seed" and r["messages_sent"] == 1
    assert r["seed"] == 11 and r["replicate"] == 1


def test_resume_reads_what_is_done_and_cuts_a_torn_last_line(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        for i in range(3):
            store.append(row_for(point(i), outcome(i)))
    path = tmp_path / RESULTS
    whole = path.read_bytes()
    path.write_bytes(whole[:-25])  # killed in the middle of the third row
    with ResultsFile.open(tmp_path) as store:
        assert store.done() == {"id00", "id01"}
        store.append(row_for(point(2), outcome(2)))
    assert path.read_bytes() == whole


def test_a_row_with_too_few_fields_is_dropped(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        store.append(row_for(point(0), outcome(0)))
    path = tmp_path / RESULTS
    with path.open("a") as fh:
        fh.write("id09,ok,tiny\n")
    with ResultsFile.open(tmp_path) as store:
        assert store.done() == {"id00"}


def test_fresh_discards_and_other_columns_refuse(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        store.append(row_for(point(0), outcome(0)))
    with ResultsFile.open(tmp_path, fresh=True) as store:
        assert store.done() == set()
    (tmp_path / RESULTS).write_text("point_id,other\n")
    with pytest.raises(StoreError, match="--fresh"):
        ResultsFile.open(tmp_path)


def test_compact_orders_rows_by_point_and_keeps_strangers(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        for i in (2, 0, 1):
            store.append(row_for(point(i), outcome(i)))
        store.compact(["id00", "id01"])
        store.append(row_for(point(3), outcome(3)))
    rows, _ = read_rows(tmp_path / RESULTS)
    assert [r["point_id"] for r in rows] == ["id00", "id01", "id02", "id03"]
    assert list(rows[0]) == list(COLUMNS)


def test_failures_file(tmp_path):
    path = write_failures(tmp_path, [Failure(point(4), 3, "worker process died")])
    lines = path.read_text().splitlines()
    assert lines[0] == "point_id,scenario,replicate,seed,params,attempts,error"
    assert lines[1].startswith("id04,tiny,4,14,epsilon=0.4,3,worker process died")


def three_rows(tmp_path):
    with ResultsFile.open(tmp_path) as store:
        for i in range(3):
            store.append(row_for(point(i), outcome(i)))
    return tmp_path / RESULTS


def test_a_damaged_row_is_reported_at_its_line_not_read_as_text(tmp_path):
    path = three_rows(tmp_path)
    lines = path.read_text().splitlines(keepends=True)
    one = COLUMNS.index("one_chaser")
    fields = lines[3].rstrip("\n").split(",")
    fields[one] = "abc"
    path.write_text("".join(lines[:3]) + ",".join(fields) + "\n")
    with pytest.raises(StoreError) as info:
        ResultsFile.open(tmp_path)
    assert str(info.value).startswith(f"{path}:4: one_chaser='abc' is not a number")
    assert "--fresh" in str(info.value)
    fields[one], fields[COLUMNS.index("seed")] = "0.5", "1.5"
    path.write_text("".join(lines[:3]) + ",".join(fields) + "\n")
    with pytest.raises(StoreError, match=r":4: seed='1.5' is not a whole number"):
        ResultsFile.open(tmp_path)
    with ResultsFile.open(tmp_path, fresh=True) as store:  # the hint works
        assert store.done() == set()


def test_bytes_that_are_not_utf8_are_reported_at_their_line(tmp_path):
    path = three_rows(tmp_path)
    data = path.read_bytes().split(b"\n")
    data[2] = data[2][:5] + b"\xff\xfe" + data[2][5:]
    path.write_bytes(b"\n".join(data))
    with pytest.raises(StoreError, match=rf"^{path}:3: not UTF-8 .*--fresh"):
        ResultsFile.open(tmp_path)
    with ResultsFile.open(tmp_path, fresh=True) as store:
        assert store.done() == set()


def test_an_output_folder_that_is_a_file_is_a_store_error(tmp_path):
    f = tmp_path / "taken"
    f.write_text("x")
    with pytest.raises(StoreError, match=rf"^{f}: cannot use as output folder: File exists"):
        ResultsFile.open(f)
    with pytest.raises(StoreError, match=rf"^{f / 'sub'}: cannot use as output folder: "):
        ResultsFile.open(f / "sub")


def test_the_failures_file_is_synced_before_the_rename(tmp_path, monkeypatch):
    import coordination.sim.sweep.store as store

    events = []
    monkeypatch.setattr(store.os, "fsync", lambda fd: events.append("fsync"))
    real_replace = store.os.replace
    monkeypatch.setattr(store.os, "replace",
                        lambda a, b: (events.append("replace"), real_replace(a, b)))  # fmt: skip
    write_failures(tmp_path, [])
    assert events == ["fsync", "replace"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["failures.csv"]
