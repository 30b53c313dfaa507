"""Figures are replaced atomically: a failed drawing leaves the old PNG and no temporary."""

import pytest

from coordination.sim.sweep import plots


def test_a_failing_savefig_leaves_the_old_figure_and_no_temporary(tmp_path):
    plt = plots._pyplot()
    path = tmp_path / "headline.png"
    fig, _ = plt.subplots()
    plots.save(fig, path, dpi=20)
    old = path.read_bytes()
    assert old.startswith(b"\x89PNG")

    def broken(fh, **kwargs):
        fh.write(b"half a png")
        raise OSError(28, "No space left on device")

    fig.savefig = broken
    with pytest.raises(OSError, match="No space"):
        plots.save(fig, path, dpi=20)
    plt.close(fig)
    assert path.read_bytes() == old
    assert [p.name for p in tmp_path.iterdir()] == ["headline.png"]
