"""The Nao's cameras through Video4Linux2: YUYV at 640x480 (or another size the driver
takes), memory-mapped streaming buffers, behind the ``Camera`` interface.

The device is reached through a small ``Device`` object (open, ioctl, mmap, close), the real
one made of ``os.open``, ``fcntl.ioctl`` and ``mmap``; tests hand in a device that serves
recorded frames through the same calls, since no camera is attached where they run.
"""

from __future__ import annotations

import ctypes
import errno
import fcntl
import mmap
import os
import select
import time

import numpy as np

from agent.platform.camera import CameraFrame

#: Device nodes of a Nao V6's two cameras (udev names).
NAO_DEVICES = {"top": "/dev/video-top", "bottom": "/dev/video-bottom"}

V4L2_BUF_TYPE_VIDEO_CAPTURE = 1
V4L2_MEMORY_MMAP = 1
V4L2_FIELD_NONE = 1
V4L2_CAP_VIDEO_CAPTURE = 0x00000001
V4L2_CAP_STREAMING = 0x04000000


def fourcc(code: str) -> int:
    """The little-endian code of a four-letter pixel format name.

    >>> hex(fourcc("YUYV"))
    '0x56595559'
    """
    a, b, c, d = (ord(ch) for ch in code)
    return a | (b << 8) | (c << 16) | (d << 24)


V4L2_PIX_FMT_YUYV = fourcc("YUYV")


class Capability(ctypes.Structure):
    _fields_ = [
        ("driver", ctypes.c_char * 16), ("card", ctypes.c_char * 32),
        ("bus_info", ctypes.c_char * 32), ("version", ctypes.c_uint32),
        ("capabilities", ctypes.c_uint32), ("device_caps", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32 * 3),
    ]  # fmt: skip


class PixFormat(ctypes.Structure):
    _fields_ = [
        (n, ctypes.c_uint32)
        for n in ("width", "height", "pixelformat", "field", "bytesperline", "sizeimage",
                  "colorspace", "priv", "flags", "ycbcr_enc", "quantization", "xfer_func")
    ]  # fmt: skip


class _FormatUnion(ctypes.Union):
    # raw_data is 200 bytes; a pointer member of the kernel's union aligns it to 8.
    _fields_ = [("pix", PixFormat), ("raw_data", ctypes.c_uint8 * 200), ("_align", ctypes.c_void_p)]


class Format(ctypes.Structure):
    _fields_ = [("type", ctypes.c_uint32), ("fmt", _FormatUnion)]


class RequestBuffers(ctypes.Structure):
    _fields_ = [
        ("count", ctypes.c_uint32), ("type", ctypes.c_uint32), ("memory", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32 * 2),
    ]  # fmt: skip


class Timeval(ctypes.Structure):
    _fields_ = [("tv_sec", ctypes.c_long), ("tv_usec", ctypes.c_long)]


class Timecode(ctypes.Structure):
    _fields_ = [
        ("type", ctypes.c_uint32), ("flags", ctypes.c_uint32), ("frames", ctypes.c_uint8),
        ("seconds", ctypes.c_uint8), ("minutes", ctypes.c_uint8), ("hours", ctypes.c_uint8),
        ("userbits", ctypes.c_uint8 * 4),
    ]  # fmt: skip


class _BufferM(ctypes.Union):
    _fields_ = [("offset", ctypes.c_uint32), ("userptr", ctypes.c_ulong),
                ("planes", ctypes.c_void_p), ("fd", ctypes.c_int32)]  # fmt: skip


class Buffer(ctypes.Structure):
    _fields_ = [
        ("index", ctypes.c_uint32), ("type", ctypes.c_uint32), ("bytesused", ctypes.c_uint32),
        ("flags", ctypes.c_uint32), ("field", ctypes.c_uint32), ("timestamp", Timeval),
        ("timecode", Timecode), ("sequence", ctypes.c_uint32), ("memory", ctypes.c_uint32),
        ("m", _BufferM), ("length", ctypes.c_uint32), ("reserved2", ctypes.c_uint32),
        ("request_fd", ctypes.c_int32),
    ]  # fmt: skip


def _ioc(direction: int, nr: int, size: int) -> int:
    return (direction << 30) | (size << 16) | (ord("V") << 8) | nr


_R, _W = 2, 1
VIDIOC_QUERYCAP = _ioc(_R, 0, ctypes.sizeof(Capability))
VIDIOC_S_FMT = _ioc(_R | _W, 5, ctypes.sizeof(Format))
VIDIOC_REQBUFS = _ioc(_R | _W, 8, ctypes.sizeof(RequestBuffers))
VIDIOC_QUERYBUF = _ioc(_R | _W, 9, ctypes.sizeof(Buffer))
VIDIOC_QBUF = _ioc(_R | _W, 15, ctypes.sizeof(Buffer))
VIDIOC_DQBUF = _ioc(_R | _W, 17, ctypes.sizeof(Buffer))
VIDIOC_STREAMON = _ioc(_W, 18, ctypes.sizeof(ctypes.c_int))
VIDIOC_STREAMOFF = _ioc(_W, 19, ctypes.sizeof(ctypes.c_int))


class Device:
    """The real device calls."""

    def open(self, path: str) -> int:
        return os.open(path, os.O_RDWR | os.O_NONBLOCK)

    def ioctl(self, fd: int, request: int, arg) -> None:
        fcntl.ioctl(fd, request, arg)

    def mmap(self, fd: int, length: int, offset: int):
        return mmap.mmap(
            fd, length, mmap.MAP_SHARED, mmap.PROT_READ | mmap.PROT_WRITE, offset=offset
        )

    def wait(self, fd: int, timeout: float) -> bool:
        ready, _, _ = select.select([fd], [], [], timeout)
        return bool(ready)

    def close(self, fd: int) -> None:
        os.close(fd)


class CameraError(OSError):
    pass


class V4L2Camera:
    """One camera device streaming YUYV frames through ``buffers`` mapped buffers."""

    def __init__(self, path: str, name: str = "top", width: int = 640, height: int = 480,
                 buffers: int = 3, device: Device | None = None, timeout: float = 1.0):  # fmt: skip
        self.name, self.path, self.timeout = name, path, timeout
        self._dev = device if device is not None else Device()
        try:
            self._fd = self._dev.open(path)
        except OSError as err:
            raise CameraError(
                err.errno, f"{path}: cannot open the camera ({err.strerror})"
            ) from None
        self._maps: list = []
        try:
            self._check_caps()
            self.width, self.height = self._set_format(width, height)
            self._map_buffers(buffers)
            self._call(VIDIOC_STREAMON, ctypes.c_int(V4L2_BUF_TYPE_VIDEO_CAPTURE), "STREAMON")
        except BaseException:
            self.close()
            raise

    def _call(self, request: int, arg, what: str) -> None:
        try:
            self._dev.ioctl(self._fd, request, arg)
        except OSError as err:
            raise CameraError(
                err.errno, f"{self.path}: VIDIOC_{what} failed ({err.strerror})"
            ) from None

    def _check_caps(self) -> None:
        cap = Capability()
        self._call(VIDIOC_QUERYCAP, cap, "QUERYCAP")
        caps = cap.device_caps or cap.capabilities
        if not (caps & V4L2_CAP_VIDEO_CAPTURE) or not (caps & V4L2_CAP_STREAMING):
            raise CameraError(errno.ENODEV, f"{self.path}: not a streaming capture device")

    def _set_format(self, width: int, height: int) -> tuple[int, int]:
        fmt = Format()
        fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE
        pix = fmt.fmt.pix
        pix.width, pix.height = width, height
        pix.pixelformat, pix.field = V4L2_PIX_FMT_YUYV, V4L2_FIELD_NONE
        self._call(VIDIOC_S_FMT, fmt, "S_FMT")
        if pix.pixelformat != V4L2_PIX_FMT_YUYV:
            raise CameraError(errno.EINVAL, f"{self.path}: the driver does not deliver YUYV")
        self._stride = pix.bytesperline or 2 * pix.width
        return int(pix.width), int(pix.height)

    def _map_buffers(self, count: int) -> None:
        req = RequestBuffers(count=count, type=V4L2_BUF_TYPE_VIDEO_CAPTURE, memory=V4L2_MEMORY_MMAP)
        self._call(VIDIOC_REQBUFS, req, "REQBUFS")
        if req.count < 1:
            raise CameraError(errno.ENOMEM, f"{self.path}: no capture buffers")
        for i in range(req.count):
            buf = Buffer(index=i, type=V4L2_BUF_TYPE_VIDEO_CAPTURE, memory=V4L2_MEMORY_MMAP)
            self._call(VIDIOC_QUERYBUF, buf, "QUERYBUF")
            self._maps.append(self._dev.mmap(self._fd, buf.length, buf.m.offset))
            self._call(VIDIOC_QBUF, buf, "QBUF")

    def capture(self) -> CameraFrame:
        """The next frame (a copy; the driver's buffer is handed straight back)."""
        deadline = time.monotonic() + self.timeout
        buf = Buffer(type=V4L2_BUF_TYPE_VIDEO_CAPTURE, memory=V4L2_MEMORY_MMAP)
        while True:
            try:
                self._dev.ioctl(self._fd, VIDIOC_DQBUF, buf)
                break
            except OSError as err:
                if err.errno != errno.EAGAIN:
                    raise CameraError(
                        err.errno, f"{self.path}: VIDIOC_DQBUF failed ({err.strerror})"
                    ) from None
            left = deadline - time.monotonic()
            if left <= 0 or not self._dev.wait(self._fd, left):
                raise CameraError(errno.ETIMEDOUT, f"{self.path}: no frame within {self.timeout} s")
        raw = np.frombuffer(self._maps[buf.index], dtype=np.uint8, count=self._stride * self.height)
        rows = raw.reshape(self.height, self._stride)[:, : 2 * self.width]
        image = rows.reshape(self.height, self.width, 2).copy()
        self._call(VIDIOC_QBUF, buf, "QBUF")
        t = buf.timestamp.tv_sec + buf.timestamp.tv_usec * 1e-6
        return CameraFrame(image, t, self.name, int(buf.sequence))

    def close(self) -> None:
        if getattr(self, "_fd", None) is None:
            return
        try:
            self._dev.ioctl(self._fd, VIDIOC_STREAMOFF, ctypes.c_int(V4L2_BUF_TYPE_VIDEO_CAPTURE))
        except OSError:
            pass
        for m in self._maps:
            close = getattr(m, "close", None)
            if close is not None:
                close()
        self._maps = []
        self._dev.close(self._fd)
        self._fd = None
