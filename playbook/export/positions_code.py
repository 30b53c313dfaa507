"""Position and heading models as generated code.

A sub-role's position model becomes the body of ``sub_role_NAME(bx, by, game_time)``, which
returns (x, y) through the same ``playbook.runtime`` call the model makes; data a model
precomputes (the samples with their mirror images and their Delaunay triangulation) is
emitted as literal tuples. Emitters are keyed by class and ``position_code`` /
``heading_code`` raise on any other type.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from playbook import positions as p
from playbook.export.literals import (
    boolean,
    name,
    number,
    pair,
    point,
    tuple_block,
    tuple_literal,
    tuple_packed,
)


def sub_role_function(sub_role: str) -> str:
    return "sub_role_" + sub_role


@dataclass(frozen=True)
class PositionCode:
    """What one position model contributes: module-level data, then the function body."""

    doc: str
    body: tuple[str, ...]
    data: tuple[str, ...] = ()


def _fixed_point(model: p.FixedPoint, sub: str) -> PositionCode:
    return PositionCode("point: a fixed point.", (f"return {point(model.at, sub + '.at')}",))


def _ball_offset(model: p.BallOffset, sub: str) -> PositionCode:
    where = sub + ".position"
    dx, dy = pair(model.offset, where + ".offset")
    x0, y0 = pair(model.minimum, where + ".min")
    x1, y1 = pair(model.maximum, where + ".max")
    variant = model.variant.replace("_", "-")
    return PositionCode(
        f"ball_offset ({variant}): clip(ball + offset, min, max).",
        (f"return ball_offset(bx, by, {dx}, {dy}, {x0}, {y0}, {x1}, {y1})",),
    )


def _samples(model: p.Samples, sub: str) -> PositionCode:
    where = sub + ".samples"
    eff = model.effective
    if not eff:
        raise ValueError(f"{where}: at least one sample is needed")
    tri = model.triangulation
    balls, targets, triangles, edges = (
        f"_{k}_{sub}" for k in ("BALLS", "TARGETS", "TRIANGLES", "EDGES")
    )
    data = (
        f"{balls} = {tuple_block(point(s.ball, where) for s in eff)}",
        f"{targets} = {tuple_block(point(s.target, where) for s in eff)}",
        f"{triangles} = {tuple_packed(tuple_literal(number(i, where) for i in t) for t in tri.triangles)}",
        f"{edges} = {tuple_packed(tuple_literal(number(i, where) for i in e) for e in tri.edges)}",
    )
    mirrored = ", mirrored in y" if model.mirror_y else ""
    if tri.triangles:
        blend = f"blended over {len(tri.triangles)} precomputed Delaunay triangles"
    elif tri.edges:
        blend = f"on one line: blended along its {len(tri.edges)} segments"
    else:
        blend = "a single sample"
    doc = f"samples: {len(model.samples)} drawn{mirrored} ({len(eff)} in all), {blend}."
    body = (
        "return interpolate(",
        f"    bx, by, {balls}, {targets}, {triangles}, {edges}",
        ")",
    )
    return PositionCode(doc, body, data)


def _team_samples(model: p.TeamSamples, sub: str) -> PositionCode:
    """The formation's ball positions and triangulation are one set of literals that all its
    sub-roles share (codegen writes a line of data once); each sub-role has its targets."""
    where = sub + ".position"
    if not model.samples:
        raise ValueError(f"{where}: at least one sample is needed")
    formation = name(model.formation, where + ".formation")
    tri = model.triangulation
    balls, triangles, edges = (f"_TEAM_{k}_{formation}" for k in ("BALLS", "TRIANGLES", "EDGES"))
    targets = f"_TARGETS_{sub}"
    data = (
        f"{balls} = {tuple_block(point(s.ball, where) for s in model.samples)}",
        f"{triangles} = {tuple_packed(tuple_literal(number(i, where) for i in t) for t in tri.triangles)}",
        f"{edges} = {tuple_packed(tuple_literal(number(i, where) for i in e) for e in tri.edges)}",
        f"{targets} = {tuple_block(point(s.target, where) for s in model.samples)}",
    )
    doc = (
        f"team_samples: this sub-role's place in the {len(model.samples)} whole-team samples "
        f"of formation {formation}, blended over their {len(tri.triangles)} Delaunay triangles."
    )
    body = (
        "return interpolate(",
        f"    bx, by, {balls}, {targets}, {triangles}, {edges}",
        ")",
    )
    return PositionCode(doc, body, data)


def _path(model: p.Path, sub: str) -> PositionCode:
    where = sub + ".path"
    if not model.waypoints:
        raise ValueError(f"{where}: at least one waypoint is needed")
    waypoints = f"_WAYPOINTS_{sub}"
    data = (f"{waypoints} = {tuple_block(point(w, where) for w in model.waypoints)}",)
    closed = boolean(bool(model.closed), where + ".closed")  # runtime tests it for truth
    speed = number(model.speed, where + ".speed")
    kind = "closed" if model.closed else "open, walked there and back"
    return PositionCode(
        f"path: {len(model.waypoints)} waypoints at {speed} m/s, {kind}, from game time 0.",
        (f"return path_point({waypoints}, {closed}, {speed}, game_time)",),
        data,
    )


def _mirror(model: p.Mirror, sub: str) -> PositionCode:
    other = sub_role_function(name(model.of, sub + ".position.of"))
    return PositionCode(
        f"mirror: {other} for the ball reflected in the x axis, reflected back.",
        (
            "mx, my = mirror_y(bx, by)",
            f"x, y = {other}(mx, my, game_time)",
            "return mirror_y(x, y)",
        ),
    )


_POSITIONS: dict[type, Callable[..., PositionCode]] = {
    p.FixedPoint: _fixed_point,
    p.BallOffset: _ball_offset,
    p.Samples: _samples,
    p.TeamSamples: _team_samples,
    p.Path: _path,
    p.Mirror: _mirror,
}

EXPORTED_POSITIONS: frozenset[type] = frozenset(_POSITIONS)


def position_code(model: object, sub: str) -> PositionCode:
    """The code of sub-role ``sub``'s position model (``sub`` already checked as a name)."""
    emit = _POSITIONS.get(type(model))
    if emit is None:
        known = ", ".join(k.kind for k in _POSITIONS)
        raise ValueError(
            f"{sub}: cannot export position type {type(model).__name__}; known: {known}"
        )
    return emit(model, sub)


def check_mirrors(sub_roles: Mapping[str, object]) -> None:
    """Every ``mirror`` names a defined sub-role and no chain of mirrors loops (the library
    would recurse forever on a loop)."""
    for start, sub in sub_roles.items():
        seen = [start]
        model = sub.position  # type: ignore[attr-defined]
        while isinstance(model, p.Mirror):
            if model.of not in sub_roles:
                raise ValueError(
                    f"sub_roles.{seen[-1]}.position.of: unknown sub-role {ascii(model.of)}"
                )
            if model.of in seen:
                raise ValueError(f"sub_roles.{start}: mirror loop {' -> '.join(seen + [model.of])}")
            seen.append(model.of)
            model = sub_roles[model.of].position  # type: ignore[attr-defined]


# Heading models -> (generated heading function, its angle argument).
HEADING_FUNCTIONS = ("heading_face_ball", "heading_fixed", "heading_face_opponent_goal")

_HEADINGS: dict[type, Callable[..., tuple[str, str]]] = {
    p.FaceBall: lambda h, sub: ("heading_face_ball", "0.0"),
    p.FixedHeading: lambda h, sub: ("heading_fixed", number(h.angle, sub + ".heading.angle")),
    p.FaceOpponentGoal: lambda h, sub: ("heading_face_opponent_goal", "0.0"),
}

EXPORTED_HEADINGS: frozenset[type] = frozenset(_HEADINGS)


def heading_code(model: object, sub: str) -> tuple[str, str]:
    emit = _HEADINGS.get(type(model))
    if emit is None:
        known = ", ".join(k.kind for k in _HEADINGS)
        raise ValueError(
            f"{sub}: cannot export heading type {type(model).__name__}; known: {known}"
        )
    return emit(model, sub)
