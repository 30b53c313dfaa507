"""The debug overlay: a frame's scanline classes, field edge, horizon, ball candidates, posts,
line points, lines and corners drawn over it (RGB, for the web view)."""

from __future__ import annotations

import numpy as np

from agent.vision.colors import display_palette
from agent.vision.yuv import frame_to_rgb

_PALETTE = display_palette()


def _put(img, xs, ys, colour, size: int = 0) -> None:
    h, w, _ = img.shape
    xs = np.asarray(xs, dtype=int)
    ys = np.asarray(ys, dtype=int)
    for dx in range(-size, size + 1):
        for dy in range(-size, size + 1):
            x, y = xs + dx, ys + dy
            ok = (x >= 0) & (x < w) & (y >= 0) & (y < h)
            img[y[ok], x[ok]] = colour


def _segment(img, a, b, colour) -> None:
    n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) + 1
    t = np.linspace(0.0, 1.0, n)
    _put(img, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), colour)


def _rect(img, left, top, right, bottom, colour) -> None:
    for a, b in (((left, top), (right, top)), ((right, top), (right, bottom)),
                 ((right, bottom), (left, bottom)), ((left, bottom), (left, top))):  # fmt: skip
        _segment(img, a, b, colour)


def draw(frame: np.ndarray, result, runs: bool = True) -> np.ndarray:
    """RGB (H, W, 3) of the frame with what ``result`` (a FrameResult) found drawn over it."""
    img = frame_to_rgb(frame)
    h, w, _ = img.shape
    s = result.scan
    if s is not None:
        if runs:
            rows = np.arange(s.height)
            for j, x in enumerate(s.cols):
                known = s.classes[:, j] > 0
                img[rows[known], x] = _PALETTE[s.classes[known, j]]
        _put(img, s.cols, np.clip(s.field_edge, 0, h - 1), (255, 0, 255), 1)
        hz = np.clip(s.horizon, -1, h)
        inside = (hz >= 0) & (hz < h)
        _put(img, s.cols[inside], hz[inside], (0, 255, 255))
    for b in result.blobs:
        _rect(img, b.u0, b.v0, b.u1, b.v1, (0, 255, 0) if b.accepted else (128, 128, 128))
    if result.ball is not None:
        t = np.linspace(0, 2 * np.pi, 64)
        cu, cv = result.ball.centre
        _put(
            img,
            cu + result.ball.radius * np.cos(t),
            cv + result.ball.radius * np.sin(t),
            (255, 0, 0),
            1,
        )
    for post in result.posts:
        colour = {"left": (255, 0, 255), "right": (0, 255, 255)}.get(post.side, (255, 255, 255))
        _rect(img, *post.rect, colour)
    xs, ys = result.line_points
    _put(img, xs, ys, (255, 0, 0), 1)
    for line in result.lines:
        a, b = line.ends
        _segment(img, a, b, (0, 0, 255))
    for c in result.corners:
        colour = (255, 255, 0) if len(c.candidates) == 1 else (255, 128, 0)
        _put(img, [c.pixel[0]], [c.pixel[1]], colour, 4)
    for r in result.robots:
        _rect(img, *r.box, (255, 0, 0) if r.team == "red" else (0, 0, 160))
    return img
