"""What goes onto the robots (``playbook bundle``): the exported playbook module, one small
config per robot (team, player number, interface, ports) and a start script.

    DIR/playbook.py           the module ``playbook export`` writes: all the robot plays by
    DIR/robots/player-N.json  {"team", "player", "interface", "port_offset", "ports": {...},
                               "navigator", "playbook": "playbook.py"}
    DIR/start.sh              ``start.sh N`` runs ``playbook agent --config robots/player-N.json``

Every file is written atomically; what a bundle holds is described in docs/deploy.md.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from agent.comm.gamecontroller import GAMECONTROLLER_PORT, RETURN_PORT
from agent.comm.team_udp import team_port
from playbook.io import write_atomic
from playbook.model import Playbook

CONFIG_KEYS = ("team", "player", "interface", "port_offset", "ports", "navigator", "playbook")

_START = """#!/bin/sh
# Start this robot's agent: ./start.sh PLAYER_NUMBER (written by 'playbook bundle').
set -eu
here=$(cd "$(dirname "$0")" && pwd)
player=${1:?usage: start.sh PLAYER_NUMBER}
shift
config="$here/robots/player-$player.json"
[ -f "$config" ] || { echo "start.sh: no config for player $player: $config" >&2; exit 1; }
exec "${PLAYBOOK:-playbook}" agent --config "$config" "$@"
"""


@dataclass(frozen=True)
class RobotConfig:
    team: int
    player: int
    interface: str = "0.0.0.0"  # broadcasts arrive only on a socket bound to any address
    port_offset: int = 0
    navigator: str = "omni"

    def as_dict(self) -> dict:
        off = self.port_offset
        return {
            "team": self.team, "player": self.player, "interface": self.interface,
            "port_offset": off, "navigator": self.navigator, "playbook": "playbook.py",
            "ports": {"team": team_port(self.team, off), "gamecontroller": GAMECONTROLLER_PORT + off,
                      "return": RETURN_PORT + off},
        }  # fmt: skip


def write_bundle(out: str | os.PathLike, pb: Playbook, source_name: str, *, team: int,
                 players: list[int], interface: str, port_offset: int = 0,
                 navigator: str = "omni") -> list[Path]:  # fmt: skip
    """Write the bundle into ``out`` (made if missing); returns the files written."""
    from playbook.export import export_source

    root = Path(out)
    (root / "robots").mkdir(parents=True, exist_ok=True)
    written = []
    module = root / "playbook.py"
    write_atomic(module, export_source(pb, source_name), backup=False)
    written.append(module)
    for n in players:
        cfg = RobotConfig(team, n, interface, port_offset, navigator).as_dict()
        path = root / "robots" / f"player-{n}.json"
        write_atomic(path, json.dumps(cfg, indent=2) + "\n", backup=False)
        written.append(path)
    start = root / "start.sh"
    write_atomic(start, _START, backup=False)
    start.chmod(0o755)
    written.append(start)
    return written


def read_config(path: str | os.PathLike) -> dict:
    """A robot config of a bundle, checked; the playbook path made absolute. ValueError with
    the file and what was expected."""
    p = Path(path)
    try:
        cfg = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ValueError(f"{p}: cannot read a robot config: {exc}") from None
    if not isinstance(cfg, dict) or sorted(cfg) != sorted(CONFIG_KEYS):
        raise ValueError(f"{p}: a robot config has exactly the keys {', '.join(CONFIG_KEYS)}")
    for key, lo, hi in (("team", 0, 255), ("player", 1, 20), ("port_offset", 0, 50000)):
        v = cfg[key]
        if not isinstance(v, int) or isinstance(v, bool) or not lo <= v <= hi:
            raise ValueError(f"{p}: {key} must be a whole number in {lo}..{hi}, got {v!r}")
    if not isinstance(cfg["interface"], str) or not isinstance(cfg["playbook"], str):
        raise ValueError(f"{p}: interface and playbook must be strings")
    cfg["playbook"] = str((p.parent.parent / cfg["playbook"]).resolve())
    return cfg
