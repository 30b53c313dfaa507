"""The JSON Schema (draft 2020-12) of the playbook format, for editors: shipped files name it
in a ``yaml-language-server`` modeline, so keys complete and typos show while typing.

It is generated from the tables the loader itself reads (the key tables of
``playbook.io.build``, CONDITION_TYPES, POSITION_TYPES, HEADING_TYPES, FLAGS, REGION_NAMES,
GAME_STATES, FIELDS), and generation fails if a table gains a key the schema does not
describe, so the two cannot drift. The schema checks shape, names and ranges; what depends on
the whole file (references, points on the named field, every team size covered) only the
loader checks.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from playbook.conditions import CONDITION_TYPES
from playbook.field import FIELDS, REGION_NAMES
from playbook.io.build import (
    BALL_IN_KEYS,
    FORMATION_CHOICE_KEYS,
    FORMATION_KEYS,
    HEADING_KEYS,
    MAX_PLAYER_NUMBER,
    MAX_TEAM_SIZE,
    PLAYBOOK_KEYS,
    POSITION_KEYS,
    RANGE_KEYS,
    RECT_KEYS,
    ROLE_KEYS,
    SAMPLE_KEYS,
    SIDES,
    SLOT_KEYS,
    STRATEGY_KEYS,
    SUB_ROLE_CHOICE_KEYS,
    SUB_ROLE_KEYS,
    TEAM_SAMPLE_KEYS,
)
from playbook.model import ASSIGNMENTS, FORMAT_VERSION, NAME_PATTERN
from playbook.positions import FLAGS, HEADING_TYPES, POSITION_TYPES
from playbook.situation import GAME_STATES

SCHEMA_FILE = Path(__file__).with_name("playbook.schema.json")
DRAFT = "https://json-schema.org/draft/2020-12/schema"

Schema = dict[str, Any]


def schema_text() -> str:
    """The schema as the text of playbook/playbook.schema.json."""
    return json.dumps(schema(), indent=2) + "\n"


def schema() -> Schema:
    """The JSON Schema of the playbook format: the top-level object, then one definition per
    part (basic values, the four tables' entries, the position and heading shapes)."""
    defs: Schema = {**_basic_defs(), **_entry_defs(), **_shape_defs()}
    return {
        "$schema": DRAFT,
        "title": "Playbook",
        "description": f"A team strategy playbook, format {FORMAT_VERSION} (docs/playbook-format.md)",
        **_top(),
        "$defs": defs,
    }


def _basic_defs() -> Schema:
    return {
        "name": {
            "type": "string",
            "pattern": f"^{NAME_PATTERN}$",
            "description": "a letter or _, then letters, digits or _, at most 64 characters",
        },
        "point": {
            "type": "array",
            "items": {"type": "number"},
            "minItems": 2,
            "maxItems": 2,
            "description": "[x, y] in metres, field frame: +x toward the opponent goal, +y left",
        },
        "seconds": {"type": "number", "minimum": 0},
        "players": {"type": "integer", "minimum": 0, "maximum": MAX_TEAM_SIZE},
        "slot": {
            "anyOf": [
                {"$ref": "#/$defs/name"},
                _object(SLOT_KEYS, {"role": _ref("name"), "sub_role": _ref("name")}),
            ],
            "description": "a role name, or a role pinned to one of its sub-roles",
        },
        "slots": _list(_ref("slot")),
        "condition": _condition(),
    }


def _entry_defs() -> Schema:
    """An entry of each of the four tables: strategy, formation, role, sub-role."""
    return {
        "strategy": _object(
            STRATEGY_KEYS,
            {
                "formations": _list(
                    _object(
                        FORMATION_CHOICE_KEYS,
                        {"formation": _ref("name"), "when": _ref("condition")},
                    )
                )
            },
        ),
        "formation": _object(
            FORMATION_KEYS,
            {
                "assign": {
                    "enum": list(ASSIGNMENTS),
                    "description": "; ".join(f"{k}: {v}" for k, v in ASSIGNMENTS.items()),
                },
                "hold": {"type": "number", "minimum": 0, "description": "seconds roles are kept"},
                "roles": _ref("slots"),
                "roles_by_players": _by_players(_ref("slots")),
                "goalie": _ref("slot"),
                "samples": {
                    **_list(
                        _object(
                            TEAM_SAMPLE_KEYS,
                            {
                                "ball": _ref("point"),
                                "positions": {
                                    "type": "object",
                                    "minProperties": 1,
                                    "propertyNames": _ref("name"),
                                    "additionalProperties": _ref("point"),
                                    "description": "sub-role -> where it stands for this ball",
                                },
                            },
                        )
                    ),
                    "description": "whole-team samples: the ball and every robot, one sample "
                    "each; their sub-roles have position {type: team_samples, formation: ...}",
                },
            },
        ),
        "role": _object(
            ROLE_KEYS,
            {
                "sub_roles": _list(
                    _object(
                        SUB_ROLE_CHOICE_KEYS,
                        {"sub_role": _ref("name"), "when": _ref("condition")},
                    )
                )
            },
        ),
        "sub_role": _object(
            SUB_ROLE_KEYS,
            {
                "position": _ref("position"),
                "heading": _ref("heading"),
                "flags": {
                    **_list({"enum": list(FLAGS)}),
                    "uniqueItems": True,
                    "description": "; ".join(f"{k}: {v}" for k, v in FLAGS.items()),
                },
            },
        ),
    }


def _shape_defs() -> Schema:
    return {
        "position": _typed(POSITION_KEYS, _position_values(), POSITION_TYPES),
        "heading": _typed(
            HEADING_KEYS,
            {"face_ball": {}, "fixed": {"angle": {"type": "number"}}, "face_opponent_goal": {}},
            HEADING_TYPES,
        ),
    }


def _top() -> Schema:
    table = {name: _table(name) for name in ("strategy", "formation", "role", "sub_role")}
    return _object(
        PLAYBOOK_KEYS,
        {
            "format": {"const": FORMAT_VERSION, "description": "the format version"},
            "name": {"type": "string", "minLength": 1},
            "description": {"type": "string"},
            "field": {"enum": list(FIELDS), "description": "spl (9 x 6 m) or nao2008 (6 x 4 m)"},
            "team_size": {
                "type": "integer",
                "minimum": 1,
                "maximum": MAX_TEAM_SIZE,
                "description": "robots at full strength, goalie included",
            },
            "goalie_number": {"type": "integer", "minimum": 1, "maximum": MAX_PLAYER_NUMBER},
            "goalie": {**_ref("slot"), "description": "the goalie's slot; absent: no goalie"},
            "default_strategy": _ref("name"),
            "strategy_by_players": _by_players(_ref("name")),
            "strategies": table["strategy"],
            "formations": table["formation"],
            "roles": table["role"],
            "sub_roles": table["sub_role"],
        },
    )


def _ref(name: str) -> Schema:
    return {"$ref": f"#/$defs/{name}"}


def _list(items: Schema) -> Schema:
    return {"type": "array", "items": items, "minItems": 1}


def _table(entry: str) -> Schema:
    return {
        "type": "object",
        "minProperties": 1,
        "propertyNames": _ref("name"),
        "additionalProperties": _ref(entry),
    }


def _by_players(value: Schema) -> Schema:
    return {
        "type": "object",
        "propertyNames": {"pattern": "^[1-9][0-9]*$"},
        "additionalProperties": value,
        "description": "by number of active field players",
    }


def _object(keys: Mapping[str, bool], values: Mapping[str, Schema]) -> Schema:
    """A mapping of exactly the loader's keys; ``values`` must describe each of them."""
    if set(keys) != set(values):
        raise ValueError(
            f"schema out of step with the loader: keys {sorted(set(keys) ^ set(values))}"
        )
    out: Schema = {
        "type": "object",
        "properties": {k: values[k] for k in keys},
        "additionalProperties": False,
    }
    required = [k for k, r in keys.items() if r]
    if required:
        out["required"] = required
    return out


def _typed(
    keys: Mapping[str, Mapping[str, bool]],
    values: Mapping[str, Mapping[str, Schema]],
    registry: Mapping[str, type],
) -> Schema:
    """A mapping whose ``type`` selects its other keys."""
    if set(keys) != set(registry) or set(values) != set(registry):
        raise ValueError(f"schema out of step with the types {', '.join(registry)}")
    return {
        "type": "object",
        "properties": {"type": {"enum": list(registry)}},
        "required": ["type"],
        "allOf": [
            {
                "if": {"properties": {"type": {"const": t}}, "required": ["type"]},
                "then": _object({"type": True, **keys[t]}, {"type": {"const": t}, **values[t]}),
            }
            for t in registry
        ],
    }


def _position_values() -> dict[str, dict[str, Schema]]:
    point = _ref("point")
    return {
        "point": {"at": point},
        "ball_offset": {"offset": point, "min": point, "max": point},
        "samples": {
            "samples": _list(_object(SAMPLE_KEYS, {"ball": point, "at": point})),
            "mirror_y": {"type": "boolean"},
        },
        "path": {
            "waypoints": _list(point),
            "speed": {"type": "number", "minimum": 0, "description": "m/s"},
            "closed": {"type": "boolean"},
        },
        "team_samples": {"formation": _ref("name")},
        "mirror": {"of": _ref("name")},
    }


def _condition() -> Schema:
    region = {"enum": list(REGION_NAMES)}
    state = {"enum": list(GAME_STATES)}
    players = _ref("players")
    values: dict[str, Schema] = {
        "always": {"const": True},
        "ball_in": {
            "anyOf": [
                region,
                _object(BALL_IN_KEYS, {"region": region, "margin": {"type": "number"}}),
            ]
        },
        "ball_in_rect": _object(RECT_KEYS, {"min": _ref("point"), "max": _ref("point")}),
        "ball_side": {"enum": list(SIDES)},
        "ball_lost_for": _ref("seconds"),
        "since_kickoff_below": _ref("seconds"),
        "game_state": {"anyOf": [state, _list(state)]},
        "field_players": {
            "anyOf": [
                players,
                {**_object(RANGE_KEYS, {"min": players, "max": players}), "minProperties": 1},
            ]
        },
        "goalie_active": {"type": "boolean"},
        "all": _list(_ref("condition")),
        "any": _list(_ref("condition")),
        "not": _ref("condition"),
    }
    if set(values) != set(CONDITION_TYPES):
        raise ValueError("schema out of step with the loader's conditions")
    return {
        "type": "object",
        "properties": {k: values[k] for k in CONDITION_TYPES},
        "additionalProperties": False,
        "minProperties": 1,
        "description": "one key, or several meaning all of them",
    }
