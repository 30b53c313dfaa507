"""Camera backends behind one interface: V4L2 (driven through a device that serves recorded
frames with the kernel's structures, since no camera is attached here), recorded frames and
the synthetic camera."""

from __future__ import annotations

import ctypes
import errno

import numpy as np
import pytest

from agent.platform import camera_v4l2 as v4l2
from agent.platform.camera import Camera, RecordedCamera
from agent.platform.camera_synthetic import SyntheticCamera
from agent.vision import process
from agent.vision.camera import look_pose
from agent.vision.dataset import save_frame, truth_of
from agent.vision.render import Scene, render

POSE = look_pose(0.51, 0.3)


class RecordedDevice:
    """A V4L2 device answering the kernel's ioctls from recorded YUYV frames."""

    def __init__(self, frames: list[bytes], yuyv: bool = True):
        self.frames, self.yuyv = list(frames), yuyv
        self.buffers: list[bytearray] = []
        self.queued: list[int] = []
        self.streaming = False
        self.sequence = 0
        self.closed = False

    def open(self, path):
        if path == "/dev/missing":
            raise FileNotFoundError(errno.ENOENT, "No such file or directory")
        return 7

    def ioctl(self, fd, request, arg):
        assert fd == 7
        if request == v4l2.VIDIOC_QUERYCAP:
            arg.driver = b"recorded"
            arg.capabilities = v4l2.V4L2_CAP_VIDEO_CAPTURE | v4l2.V4L2_CAP_STREAMING
        elif request == v4l2.VIDIOC_S_FMT:
            pix = arg.fmt.pix
            assert arg.type == v4l2.V4L2_BUF_TYPE_VIDEO_CAPTURE
            if not self.yuyv:
                pix.pixelformat = v4l2.fourcc("MJPG")
            self.size = (pix.width, pix.height)
            pix.bytesperline = 2 * pix.width
            pix.sizeimage = 2 * pix.width * pix.height
        elif request == v4l2.VIDIOC_REQBUFS:
            arg.count = min(arg.count, 2)
            self.buffers = [bytearray(2 * self.size[0] * self.size[1]) for _ in range(arg.count)]
        elif request == v4l2.VIDIOC_QUERYBUF:
            arg.length = len(self.buffers[arg.index])
            arg.m.offset = arg.index * arg.length
        elif request == v4l2.VIDIOC_QBUF:
            self.queued.append(arg.index)
        elif request == v4l2.VIDIOC_STREAMON:
            self.streaming = True
        elif request == v4l2.VIDIOC_STREAMOFF:
            self.streaming = False
        elif request == v4l2.VIDIOC_DQBUF:
            if not (self.streaming and self.frames and self.queued):
                raise BlockingIOError(errno.EAGAIN, "Resource temporarily unavailable")
            i = self.queued.pop(0)
            data = self.frames.pop(0)
            self.buffers[i][: len(data)] = data
            arg.index, arg.bytesused, arg.sequence = i, len(data), self.sequence
            arg.timestamp.tv_sec, arg.timestamp.tv_usec = 100 + self.sequence, 500000
            self.sequence += 1
        else:
            raise AssertionError(f"unexpected ioctl {request:#x}")

    def mmap(self, fd, length, offset):
        return memoryview(self.buffers[offset // length])

    def wait(self, fd, timeout):
        return bool(self.frames)

    def close(self, fd):
        self.closed = True


def _recorded(n: int, size=(640, 480)):
    from agent.vision.camera import Intrinsics

    out = []
    for k in range(n):
        scene = Scene(ball=(1.0 + 0.5 * k, 0.1))
        out.append(
            render(scene, (0.0, 0.0, 0.0), POSE, Intrinsics(*size), rng=np.random.default_rng(k))
        )
    return out


def test_kernel_structure_sizes_and_request_numbers():
    # The x86-64 / aarch64 Linux ABI (videodev2.h).
    assert ctypes.sizeof(v4l2.Capability) == 104
    assert ctypes.sizeof(v4l2.Format) == 208
    assert ctypes.sizeof(v4l2.Buffer) == 88
    assert v4l2.VIDIOC_QUERYCAP == 0x80685600
    assert v4l2.VIDIOC_S_FMT == 0xC0D05605
    assert v4l2.VIDIOC_DQBUF == 0xC0585611
    assert v4l2.VIDIOC_STREAMON == 0x40045612


def test_v4l2_camera_delivers_recorded_frames_the_vision_reads():
    frames = _recorded(3)
    dev = RecordedDevice([f.frame.tobytes() for f in frames])
    cam = v4l2.V4L2Camera("/dev/video-top", device=dev, timeout=0.2)
    assert isinstance(cam, Camera)
    assert (cam.width, cam.height) == (640, 480)
    for k, f in enumerate(frames):
        got = cam.capture()
        assert got.sequence == k and got.time_s == pytest.approx(100.5 + k)
        assert np.array_equal(got.image, f.frame)
        ball = process(got.image, POSE).ball
        assert ball is not None and ball.distance == pytest.approx(1.0 + 0.5 * k, rel=0.05)
    with pytest.raises(v4l2.CameraError, match="no frame within"):
        cam.capture()
    cam.close()
    assert dev.closed and not dev.streaming
    cam.close()  # twice is fine


def test_v4l2_camera_errors_name_the_device():
    with pytest.raises(v4l2.CameraError, match="/dev/missing: cannot open"):
        v4l2.V4L2Camera("/dev/missing", device=RecordedDevice([]))
    dev = RecordedDevice([], yuyv=False)
    with pytest.raises(v4l2.CameraError, match="does not deliver YUYV"):
        v4l2.V4L2Camera("/dev/video0", device=dev)
    assert dev.closed


def test_recorded_camera_plays_saved_and_raw_frames(tmp_path):
    frames = _recorded(2, size=(320, 240))
    npz = tmp_path / "a.npz"
    save_frame(npz, frames[0], truth_of(Scene(ball=(1.0, 0.1)), (0.0, 0.0, 0.0), frames[0]))
    raw = tmp_path / "b.yuyv"
    raw.write_bytes(frames[1].frame.tobytes())
    cam = RecordedCamera([npz, raw], width=320, height=240)
    assert np.array_equal(cam.capture().image, frames[0].frame)
    assert np.array_equal(cam.capture().image, frames[1].frame)
    assert cam.capture().sequence == 2  # and round again
    with pytest.raises(ValueError, match="b.yuyv"):
        RecordedCamera([raw])  # 320x240 bytes read as 640x480


def test_synthetic_camera_renders_the_world_it_is_handed():
    scene = Scene(ball=(1.5, 0.0))
    cam = SyntheticCamera(lambda: (scene, (0.0, 0.0, 0.0), POSE, 2.5), width=320, height=240)
    f = cam.capture()
    assert f.image.shape == (240, 320, 2) and f.time_s == 2.5
    ball = process(f.image, POSE).ball
    assert ball is not None and ball.distance == pytest.approx(1.5, rel=0.05)
