"""The compiled code's disk cache is named by a digest of the sources: numba itself checks
only the stamp of a function's own file, so a kernel calling a compiled function of another
file kept the old machine code after that file changed (seen with numba 0.68)."""

import os

import pytest

from coordination import fast


def _tree(root, files):
    for rel, text in files.items():
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def test_the_digest_follows_every_compiled_source(tmp_path):
    _tree(tmp_path, {
        "coordination/fast/a.py": "A = 1\n", "coordination/params.py": "B = 2\n",
        "playbook/runtime.py": "def clip(v): return v\n", "playbook/model.py": "C = 3\n",
    })  # fmt: skip
    first = fast.source_digest(tmp_path)
    assert fast.source_digest(tmp_path) == first
    (tmp_path / "playbook" / "model.py").write_text("C = 4\n")  # not compiled from
    assert fast.source_digest(tmp_path) == first
    for rel, text in (("coordination/params.py", "B = 3\n"), ("playbook/runtime.py", "x = 1\n")):
        (tmp_path / rel).write_text(text)
        assert fast.source_digest(tmp_path) != first
        first = fast.source_digest(tmp_path)
    (tmp_path / "coordination" / "fast" / "b.py").write_text("")
    assert fast.source_digest(tmp_path) != first


def test_the_cache_is_in_the_digests_directory():
    assert os.path.basename(fast.cache_dir()) == f"numba-{fast.source_digest()}"


def test_older_sources_caches_are_deleted_and_nothing_else(tmp_path):
    keep = os.path.basename(fast.cache_dir())
    old = ["numba-0123456789abcdef", "numba-fedcba9876543210"]
    others = ["numba-short", "notnumba-0123456789abcdef", keep]
    for name in old + others:
        (tmp_path / name).mkdir()
        (tmp_path / name / "k.nbi").write_bytes(b"x")
    (tmp_path / "numba-aaaaaaaaaaaaaaaa").write_text("a file, not a cache folder")
    gone = fast.prune_caches(str(tmp_path))
    assert sorted(os.path.basename(g) for g in gone) == old
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([*others, "numba-aaaaaaaaaaaaaaaa"])
    assert fast.prune_caches(str(tmp_path)) == []


@pytest.mark.skipif(not fast.JIT_ENABLED, reason="the JIT is off")
def test_jit_caches_there():
    import numba

    fast.jit(lambda x: x + 1)
    assert numba.config.CACHE_DIR == fast.cache_dir()
