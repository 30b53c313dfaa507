"""Each agent's belief drawn on the live field (agents on their own vision and Monte Carlo
localization): a subsample of its particles as dots, each with a short tick along its
heading, and the ellipse of its position covariance (``ELLIPSE_SIGMAS`` standard deviations)
around the estimate, in the robot's team colour. One toggle shows or hides them all.

The geometry is pure (``ellipse``, ``belief_segments``), the scene nodes are one point cloud
and one set of line segments, updated in place."""

from __future__ import annotations

import math

import numpy as np
import viser

from coordination.sim.beliefs import RobotBelief

ELLIPSE_SIGMAS = 2.0  # the ellipse at two standard deviations (86 % of a 2-D Gaussian)
ELLIPSE_POINTS = 36
TICK_M = 0.08  # a particle's heading tick
Z_BELIEF = 0.015
BELIEF_COLOURS = {0: (255, 120, 40), 1: (60, 170, 255)}  # by team: home, away
PARTICLE_SIZE = 0.03


def ellipse(mean: tuple[float, float], cov, sigmas: float = ELLIPSE_SIGMAS,
            n: int = ELLIPSE_POINTS) -> np.ndarray:  # fmt: skip
    """``n`` points (n, 2) on the ellipse of the 2x2 covariance ``cov`` about ``mean``, at
    ``sigmas`` standard deviations: semi-axes along the eigenvectors, ``sigmas`` times the
    roots of the eigenvalues.

    >>> np.round(ellipse((1.0, 0.0), ((0.04, 0.0), (0.0, 0.01)), 2.0, 4), 6).tolist()
    [[1.4, 0.0], [1.0, 0.2], [0.6, 0.0], [1.0, -0.2]]
    """
    c = np.asarray(cov, dtype=float)
    values, vectors = np.linalg.eigh((c + c.T) / 2.0)
    radii = sigmas * np.sqrt(np.clip(values, 0.0, None))
    a = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    unit = np.stack([np.cos(a), np.sin(a)], axis=1)
    # eigh sorts the eigenvalues ascending; the larger axis goes first, so the first point
    # lies at the end of the major axis.
    axes = vectors[:, ::-1] * radii[::-1]
    return np.asarray(mean, dtype=float) + unit @ axes.T


def belief_segments(beliefs: dict[int, RobotBelief], teams: dict[int, int]
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """(segments (m, 2, 3), their colours (m, 2, 3), particle points (k, 3), their colours
    (k, 3)) for every robot's belief: the closed ellipse and one heading tick per particle.
    ``teams``: robot index -> team (for the colour)."""
    segs, seg_cols, pts, pt_cols = [], [], [], []
    for i, b in sorted(beliefs.items()):
        colour = BELIEF_COLOURS.get(teams.get(i, 0), (255, 255, 255))
        ring = ellipse(b.pose[:2], b.covariance_xy)
        ring3 = np.column_stack([ring, np.full(len(ring), Z_BELIEF)])
        mine = [np.stack([ring3, np.roll(ring3, -1, axis=0)], axis=1)]
        p = np.asarray(b.particles, dtype=float).reshape(-1, 3)
        if len(p):
            base = np.column_stack([p[:, :2], np.full(len(p), Z_BELIEF)])
            tick = np.column_stack([np.cos(p[:, 2]), np.sin(p[:, 2]), np.zeros(len(p))])
            mine.append(np.stack([base, base + TICK_M * tick], axis=1))
            pts.append(base)
            pt_cols.append(np.tile(colour, (len(p), 1)))
        mine_all = np.concatenate(mine)
        segs.append(mine_all)
        seg_cols.append(np.tile(colour, (len(mine_all), 2, 1)))
    return (
        _stack(segs, (0, 2, 3), np.float32), _stack(seg_cols, (0, 2, 3), np.uint8),
        _stack(pts, (0, 3), np.float32), _stack(pt_cols, (0, 3), np.uint8),
    )  # fmt: skip


def _stack(parts: list[np.ndarray], empty: tuple[int, ...], dtype) -> np.ndarray:
    return np.concatenate(parts).astype(dtype) if parts else np.zeros(empty, dtype)


class BeliefLayer:
    """The scene nodes of the beliefs; ``show`` draws the frame's, ``hide`` clears them."""

    def __init__(self, scene: viser.SceneApi, name: str = "/live/beliefs") -> None:
        self._scene = scene
        self._name = name
        self.enabled = True
        self.drawn = 0  # robots whose belief is on the field now (for tests)
        self._lines = scene.add_line_segments(
            f"{name}/lines", np.zeros((1, 2, 3), np.float32), (255, 255, 255),
            thickness=0.012, visible=False,
        )  # fmt: skip
        self._points = scene.add_point_cloud(
            f"{name}/particles", np.zeros((1, 3), np.float32), np.zeros((1, 3), np.uint8),
            point_size=PARTICLE_SIZE, point_shape="circle", visible=False,
        )  # fmt: skip

    def show(self, beliefs: dict[int, RobotBelief], teams: dict[int, int]) -> None:
        if not self.enabled or not beliefs:
            self.hide()
            return
        segs, seg_cols, pts, pt_cols = belief_segments(beliefs, teams)
        self._lines.points, self._lines.colors = segs, seg_cols
        self._lines.visible = True
        if len(pts):
            self._points.points, self._points.colors = pts, pt_cols
            self._points.visible = True
        else:
            self._points.visible = False
        self.drawn = len(beliefs)

    def hide(self) -> None:
        self._lines.visible = False
        self._points.visible = False
        self.drawn = 0
