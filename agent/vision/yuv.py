"""Colour conversion and the YUYV (YUV 4:2:2) frame layout the Nao's cameras deliver.

A frame is a numpy uint8 array of shape ``(H, W, 2)``: ``frame[r, c, 0]`` is the luma Y of
pixel (c, r); ``frame[r, c, 1]`` is U when c is even and V when c is odd, shared by the pixel
pair (c & ~1, c | 1). It is the camera's byte buffer ``Y0 U0 Y1 V0 Y2 U2 ...`` row by row,
reshaped; ``as_frame`` also accepts that buffer as ``(H, 2W)``. Full-range BT.601 (JPEG) YUV.
"""

from __future__ import annotations

import numpy as np

_RGB_TO_YUV = np.array(
    [[0.299, 0.587, 0.114], [-0.168736, -0.331264, 0.5], [0.5, -0.418688, -0.081312]],
    dtype=np.float32,
)
_YUV_TO_RGB = np.linalg.inv(_RGB_TO_YUV).astype(np.float32)
_OFFSET = np.array([0.0, 128.0, 128.0], dtype=np.float32)


def rgb_to_yuv(rgb: np.ndarray) -> np.ndarray:
    """RGB (..., 3) in 0..255 to float YUV (..., 3), U and V centred on 128.

    >>> [round(v) for v in rgb_to_yuv(np.array([255.0, 255.0, 255.0]))]
    [255, 128, 128]
    """
    return np.asarray(rgb, dtype=np.float32) @ _RGB_TO_YUV.T + _OFFSET


def yuv_to_rgb(yuv: np.ndarray) -> np.ndarray:
    """Float YUV (..., 3) to uint8 RGB (..., 3), clipped."""
    rgb = (np.asarray(yuv, dtype=np.float32) - _OFFSET) @ _YUV_TO_RGB.T
    return np.clip(rgb + 0.5, 0, 255).astype(np.uint8)


def as_frame(buffer: np.ndarray) -> np.ndarray:
    """The ``(H, W, 2)`` view of a YUYV buffer given as ``(H, W, 2)`` or ``(H, 2W)`` uint8."""
    a = np.asarray(buffer)
    if a.dtype != np.uint8:
        raise ValueError(f"a YUYV frame is uint8, not {a.dtype}")
    if a.ndim == 2 and a.shape[1] % 4 == 0:
        return a.reshape(a.shape[0], a.shape[1] // 2, 2)
    if a.ndim == 3 and a.shape[2] == 2 and a.shape[1] % 2 == 0:
        return a
    raise ValueError(f"a YUYV frame has shape (H, W, 2) or (H, 2W) with W even, not {a.shape}")


def pack_yuyv(yuv: np.ndarray) -> np.ndarray:
    """Float or uint8 YUV (H, W, 3) to a YUYV frame (H, W, 2): chroma averaged over pixel
    pairs, as the sensor's 4:2:2 subsampling does."""
    yuv = np.asarray(yuv, dtype=np.float32)
    h, w, _ = yuv.shape
    frame = np.empty((h, w, 2), dtype=np.uint8)
    frame[..., 0] = np.clip(yuv[..., 0] + 0.5, 0, 255)
    u = 0.5 * (yuv[:, 0::2, 1] + yuv[:, 1::2, 1])
    v = 0.5 * (yuv[:, 0::2, 2] + yuv[:, 1::2, 2])
    frame[:, 0::2, 1] = np.clip(u + 0.5, 0, 255)
    frame[:, 1::2, 1] = np.clip(v + 0.5, 0, 255)
    return frame


def unpack_yuyv(frame: np.ndarray) -> np.ndarray:
    """A YUYV frame to uint8 YUV (H, W, 3), each pixel given its pair's chroma."""
    f = as_frame(frame)
    h, w, _ = f.shape
    out = np.empty((h, w, 3), dtype=np.uint8)
    out[..., 0] = f[..., 0]
    out[..., 1] = np.repeat(f[:, 0::2, 1], 2, axis=1)
    out[..., 2] = np.repeat(f[:, 1::2, 1], 2, axis=1)
    return out


def swap_uv(frame: np.ndarray) -> np.ndarray:
    """A copy of the frame with U and V exchanged (the fault of the seed's section 2.7.2)."""
    f = as_frame(frame)
    out = f.copy()
    out[:, 0::2, 1] = f[:, 1::2, 1]
    out[:, 1::2, 1] = f[:, 0::2, 1]
    return out


def frame_to_rgb(frame: np.ndarray) -> np.ndarray:
    """A YUYV frame as uint8 RGB (H, W, 3), for display."""
    return yuv_to_rgb(unpack_yuyv(frame))
