"""`playbook vision-frames`: a seeded data set of frames with ground truth."""

import numpy as np

from agent.commands.vision_frames import main
from agent.vision.dataset import load_frame


def test_frames_are_saved_with_truth_and_repeat_for_a_seed(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    assert (
        main(["--out", str(a), "--frames", "2", "--seed", "7", "--size", "320x240", "--detect"])
        == 0
    )
    assert main(["--out", str(b), "--frames", "2", "--seed", "7", "--size", "320x240"]) == 0
    out = capsys.readouterr().out
    assert out.count("vision: ball") == 2
    for name in ("frame-00000.npz", "frame-00001.npz"):
        fa, fb = load_frame(a / name), load_frame(b / name)
        assert fa.frame.shape == (240, 320, 2)
        assert np.array_equal(fa.frame, fb.frame) and fa.truth == fb.truth
        assert fa.truth is not None and len(fa.truth.robot_pose) == 3


def test_an_unwritable_folder_is_reported(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["--out", str(blocker / "sub"), "--frames", "1"]) == 1
    assert "cannot make the folder" in capsys.readouterr().err
