"""The ball (section 2.3): blobbing with soft orange, candidates largest first, the three
filter families (where it is, how round it is with the occlusion scan in eight directions,
what surrounds it), and the distance from its size or, when occluded, from a circle fit."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from agent.vision.camera import Camera
from agent.vision.colors import SOFT, Color, lut, member, scan_classes
from agent.vision.geometry import expected_radius_px, fit_circle, point_on_plane, sphere_from_size
from agent.vision.params import VisionParams
from agent.vision.scan import Scan, box_of, classify_box
from agent.vision.table import ColorTable

_ORANGEISH = lut(scan_classes(Color.ORANGE))
_SOFT = lut(set(SOFT))
_DIRECTIONS = ((1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1), (0, 1), (1, 1))
DIRECTION_NAMES = ("E", "NE", "N", "NW", "W", "SW", "S", "SE")
_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class BallPercept:
    centre: tuple[float, float]  # pixel (u, v)
    radius: float  # px
    distance: float  # m, robot ground frame origin to the ball's centre, on the ground
    bearing: float  # rad, counter-clockwise from the robot's +x
    position: tuple[float, float]  # robot ground frame, m
    certainty: float  # 0..1
    occluded: tuple[tuple[str, str], ...] = ()  # (direction, what blocks it: a class or "frame")
    from_fit: bool = False  # radius from a circle fit (occluded ball)


@dataclass(frozen=True)
class Blob:
    """A candidate, in pixels, for the debug overlay."""

    u0: int
    v0: int
    u1: int
    v1: int
    accepted: bool
    reason: str


def find_ball(frame, camera: Camera, table: ColorTable, scan: Scan, p: VisionParams):
    """(BallPercept or None, the candidate blobs examined)."""
    mask = member(scan.classes, _ORANGEISH)
    box = box_of(mask)
    if box is None:
        return None, ()
    br, _, bc, _ = box  # the blobs are found in the block of the mask that holds them
    labels, n = ndimage.label(mask[box[0] : box[1], box[2] : box[3]], structure=_EIGHT)
    sizes = np.bincount(labels.ravel())[1:]
    slices = ndimage.find_objects(labels)
    order = [i for i in np.argsort(-sizes, kind="stable") if sizes[i] >= p.ball_min_pixels]
    blobs = []
    for i in order[:5]:
        sl = slices[i]
        seed_r, seed_j = np.argwhere(labels[sl] == i + 1)[0]
        r0, c0 = br + sl[0].start, bc + sl[1].start
        seed = (int(r0 + seed_r), int(scan.cols[c0 + seed_j]))
        u0 = int(scan.cols[c0]) - int(p.column_step)
        u1 = int(scan.cols[bc + sl[1].stop - 1]) + int(p.column_step)
        found, blob = _examine(frame, camera, table, p, seed, (r0, br + sl[0].stop, u0, u1))
        blobs.append(blob)
        if found is not None:
            return found, tuple(blobs)
    return None, tuple(blobs)


def _examine(frame, camera, table, p, seed, box):
    h, w, _ = frame.shape
    r0, r1, u0, u1 = box
    grow = max(4, (r1 - r0) // 2, (u1 - u0) // 2)
    r0, r1 = max(0, r0 - grow), min(h, r1 + grow)
    c0, c1 = max(0, u0 - grow), min(w, u1 + grow)
    cls, c0 = classify_box(frame, table, r0, r1, c0, c1)
    orange = _ORANGEISH[cls]
    lab, _ = ndimage.label(orange, structure=_EIGHT)
    k = lab[seed[0] - r0, seed[1] - c0]
    comp = lab == k
    rr, cc = np.nonzero(comp)
    bbox = (int(c0 + cc.min()), int(r0 + rr.min()), int(c0 + cc.max()), int(r0 + rr.max()))
    count = len(rr)
    soft = float(_SOFT[cls[comp]].mean())
    cu, cv = float(cc.mean()) + 0.5, float(rr.mean()) + 0.5  # window coordinates
    reach, blockers = _occlusion_scan(comp, cls, cu, cv, (r0, c0), (h, w))
    at_frame = bbox[0] <= 0 or bbox[1] <= 0 or bbox[2] >= w - 1 or bbox[3] >= h - 1
    r_area = math.sqrt(count / math.pi)
    occluded = at_frame or (reach.min() < 0.7 * reach.max() and reach.max() > 2)
    from_fit = False
    centre_w = (cu, cv)
    radius = r_area
    if occluded:
        fit = _fit_visible_edge(comp, cls, (r0, c0), (h, w))
        if fit is not None and fit[2] >= r_area:
            centre_w, radius, from_fit = (fit[0], fit[1]), fit[2], True
    u, v = c0 + centre_w[0], r0 + centre_w[1]
    reject = _filters(camera, p, cls, comp, centre_w, u, v, radius, count, soft, occluded, bbox)
    blob = Blob(*bbox, accepted=reject is None, reason=reject or "ball")
    if reject is not None:
        return None, blob
    ball_r = p.field.ball_diameter / 2.0
    by_size = sphere_from_size(camera, u, v, radius, ball_r)
    by_pose = point_on_plane(camera, u, v, ball_r)
    x, y = (
        by_pose if (by_pose is not None and not from_fit and _near(by_pose, by_size)) else by_size
    )
    occl = tuple(
        (DIRECTION_NAMES[i], blockers[i]) for i in range(8) if reach[i] < 0.7 * reach.max()
    )
    certainty = float(np.clip(1.0 - soft, 0.0, 1.0) * (0.7 if occluded else 1.0))
    percept = BallPercept(
        (u, v), radius, math.hypot(x, y), math.atan2(y, x), (x, y), certainty, occl, from_fit
    )
    return percept, blob


def _near(a, b, rel: float = 0.35) -> bool:
    da, db = math.hypot(*a), math.hypot(*b)
    return abs(da - db) <= rel * max(db, 1e-9)


def _occlusion_scan(comp, cls, cu, cv, origin, size):
    """How far the blob reaches from its centre in each of eight directions (px), and what
    stops it there: a class name, "frame" at the image's edge, "open" inside the window."""
    hh, ww = comp.shape
    steps = np.arange(1, hh + ww + 2)
    reach = np.zeros(8)
    blockers = []
    for i, (dx, dy) in enumerate(_DIRECTIONS):
        # The pixels the ray from the centre passes, up to the window's edge (rounded as
        # Python rounds, half to even, which is what np.rint does).
        xs = np.rint(cu - 0.5 + dx * steps).astype(int)
        ys = np.rint(cv - 0.5 + dy * steps).astype(int)
        inside = (xs >= 0) & (xs < ww) & (ys >= 0) & (ys < hh)
        k_out = int(np.argmin(inside))  # the first step out of the window
        hit = comp[ys[:k_out], xs[:k_out]]
        # The ray stops at the first two misses in a row; a single miss is bridged.
        double = np.flatnonzero(~hit[:-1] & ~hit[1:])
        stop = int(double[0]) if len(double) else k_out
        hits = np.flatnonzero(hit[:stop])
        n = int(hits[-1]) + 1 if len(hits) else 0
        misses = np.flatnonzero(~hit[: stop + 1])
        what = Color(int(cls[ys[misses[-1]], xs[misses[-1]]])).name if len(misses) else "open"
        if not len(double):
            gx, gy = origin[1] + xs[k_out], origin[0] + ys[k_out]
            if not (0 <= gx < size[1] and 0 <= gy < size[0]):
                what = "frame"
        reach[i] = n * math.hypot(dx, dy)
        blockers.append(what)
    return reach, tuple(blockers)


def grow(mask: np.ndarray, k: int) -> np.ndarray:
    """``mask`` dilated ``k`` times by 8-connectivity, outside counting as False (what
    ``ndimage.binary_dilation`` with a 3x3 square gives): a (2k+1)-square dilation, done as
    shifted ors along each axis, which is much quicker on a ball's small window."""
    h, w = mask.shape
    rows = np.zeros((h + 2 * k, w), dtype=bool)
    for d in range(2 * k + 1):
        rows[d : d + h] |= mask
    rows = rows[k : k + h]
    out = np.zeros((h, w + 2 * k), dtype=bool)
    for d in range(2 * k + 1):
        out[:, d : d + w] |= rows
    return out[:, k : k + w]


def _fit_visible_edge(comp, cls, origin, size):
    """Circle through the blob's edge pixels that border the background it lies on (green,
    white), not the frame's edge or an occluder."""
    edge = comp & ~ndimage.binary_erosion(comp, structure=_EIGHT)
    hh, ww = comp.shape
    yy, xx = np.nonzero(edge)
    gx, gy = origin[1] + xx, origin[0] + yy
    inside = (gx > 0) & (gy > 0) & (gx < size[1] - 1) & (gy < size[0] - 1)
    ring = grow(comp, 2) & ~comp
    ground = ring & _GROUND[cls]
    near_ground = grow(ground, 2)[yy, xx]
    keep = inside & near_ground
    if keep.sum() < 6:
        return None
    fit = fit_circle(xx[keep] + 0.5, yy[keep] + 0.5)
    if fit is None:
        return None
    return fit[0], fit[1], fit[2] + 0.5


def _filters(camera, p, cls, comp, centre_w, u, v, radius, count, soft, occluded, bbox):
    """None when the blob passes, else why it failed."""
    small = radius < p.scaled(camera.intrinsics.width, p.ball_small_radius)
    # Where is it? On the field, below the horizon, about as big as a ball there would be.
    horizon = float(camera.horizon_rows(np.array([u]))[0])
    if v < horizon:
        return "above the horizon"
    ball_r = p.field.ball_diameter / 2.0
    at = point_on_plane(camera, u, v, ball_r)
    if at is None:
        return "no ground there"
    expected = expected_radius_px(camera, at[0], at[1], ball_r, ball_r)
    lo, hi = (0.55, 1.7) if small else (0.5, 1.7)
    if not (lo * expected <= radius <= hi * expected):
        return f"radius {radius:.1f} px where a ball would be {expected:.1f} px"
    if soft > (0.2 if small else p.ball_max_soft):
        return f"{soft:.0%} soft orange"
    # How round is it?
    if not occluded:
        fill = count / (math.pi * radius * radius)
        w, h = bbox[2] - bbox[0] + 1, bbox[3] - bbox[1] + 1
        aspect = w / h
        if not (0.6 <= fill <= 1.35) or not (0.6 <= aspect <= 1.65):
            return f"not round (fill {fill:.2f}, aspect {aspect:.2f})"
    # What surrounds it? Evidence against a red uniform: green, and little red.
    ring = grow(comp, 3) & ~grow(comp, 1)
    around = cls[ring]
    if len(around):
        red = float(_RED[around].mean())
        ground = float(_GROUND[around].mean())
        if red > (0.15 if small else 0.35):
            return f"{red:.0%} red around it"
        if small and ground < 0.25:
            return f"{ground:.0%} field around a small ball"
    return None


_RED = lut(scan_classes(Color.RED) - {Color.RED_ORANGE} | {Color.RED})
_GROUND = lut({Color.GREEN, Color.WHITE, Color.BLUE_GREEN, Color.YELLOW_WHITE})
