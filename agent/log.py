"""Per-frame logs that replay (B-Human style): every frame's inputs (percept, team packets
heard, GameController packets) and decisions, as a stream of msgpack maps.

The first map is the header (who, which playbook module, the agent's configuration); each
further map is one frame. ``replay`` runs a fresh Brain over the logged inputs and reports
every frame whose output differs. The file is written as ``PATH.part`` and renamed to
``PATH`` when closed, so a reader never sees a half-written log under the final name.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

import msgpack

from agent.brain import AgentConfig, Brain, FrameInput, FrameOutput
from agent.playbook_module import ExportedPlaybook, load_module
from coordination.sim.wire import brain_from_wire, brain_to_wire

FORMAT = "nbplaybook-agent-log"
VERSION = 1


class LogError(ValueError):
    """A file that is not an agent log (or is damaged)."""


def config_to_dict(c: AgentConfig) -> dict:
    return {"navigator": c.navigator, "send_rate_hz": c.send_rate_hz,
            "brain": brain_to_wire(c.brain)}  # fmt: skip


def config_from_dict(d: dict) -> AgentConfig:
    return AgentConfig(brain=brain_from_wire(d["brain"]), navigator=d.get("navigator", "omni"),
                       send_rate_hz=d.get("send_rate_hz", 6.0))  # fmt: skip


def _input(inp: FrameInput) -> dict:
    p = inp.percept
    return {"t": inp.time_s, "percept": None if p is None else [list(p[0]), list(p[1]), *p[2:]],
            "team": list(inp.team_packets), "gc": list(inp.gc_packets),
            "may_send": inp.may_send}  # fmt: skip


def _output(out: FrameOutput) -> dict:
    m, d = out.motion, out.decision
    return {
        "motion": [m.kind.value, list(m.target) if m.target else None, list(m.velocity)],
        "head": [out.head.yaw, out.head.pitch],
        "decision": [list(d.target), d.role, d.sub_role, d.formation, d.chasing, d.kick,
                     d.backup, list(d.ball), d.ball_lost_for, d.chase_time],
        "packet": out.packet, "states": list(out.states),
    }  # fmt: skip


def _frame_input(rec: dict) -> FrameInput:
    p = rec["percept"]
    percept = None if p is None else (tuple(p[0]), tuple(p[1]), p[2], p[3], p[4])
    return FrameInput(rec["t"], percept, tuple(rec["team"]), tuple(rec["gc"]),
                      rec.get("may_send"))  # fmt: skip


class FrameLog:
    def __init__(self, path: str | os.PathLike, *, team: int, player: int, playbook: Path,
                 config: AgentConfig) -> None:  # fmt: skip
        self.path = Path(path)
        self._part = self.path.with_name(self.path.name + ".part")
        self._fh = open(self._part, "wb")  # noqa: SIM115 - closed in close()
        self._packer = msgpack.Packer(use_bin_type=True)
        digest = hashlib.sha256(Path(playbook).read_bytes()).hexdigest()
        self._write({"format": FORMAT, "version": VERSION, "team": team, "player": player,
                     "playbook": str(Path(playbook).resolve()), "playbook_sha256": digest,
                     "config": config_to_dict(config)})  # fmt: skip

    def _write(self, obj: dict) -> None:
        self._fh.write(self._packer.pack(obj))

    def frame(self, inp: FrameInput, out: FrameOutput) -> None:
        self._write({"in": _input(inp), "out": _output(out)})

    def close(self) -> None:
        if not self._fh.closed:
            self._fh.flush()
            os.fsync(self._fh.fileno())
            self._fh.close()
            os.replace(self._part, self.path)


@dataclass(frozen=True)
class ReplayResult:
    frames: int
    differing: tuple[int, ...]  # frame indices whose output differs from the log's
    first_difference: str  # what differed first ("" when nothing did)


def read_log(path: str | os.PathLike) -> tuple[dict, list[dict]]:
    try:
        with open(path, "rb") as fh:
            items = list(msgpack.Unpacker(fh, raw=False))
    except (OSError, ValueError, msgpack.ExtraData) as exc:
        raise LogError(f"{path}: cannot be read as an agent log: {exc}") from None
    if not items or not isinstance(items[0], dict) or items[0].get("format") != FORMAT:
        raise LogError(f"{path}: not an agent log (no '{FORMAT}' header)")
    if items[0].get("version") != VERSION:
        raise LogError(f"{path}: log version {items[0].get('version')}, expected {VERSION}")
    frames = items[1:]
    for i, f in enumerate(frames):
        if not isinstance(f, dict) or "in" not in f or "out" not in f:
            raise LogError(f"{path}: frame {i} is damaged")
    return items[0], frames


def replay(path: str | os.PathLike, playbook: str | os.PathLike | None = None) -> ReplayResult:
    """Run the logged inputs through a fresh Brain; which frames decide differently."""
    header, frames = read_log(path)
    module_path = Path(playbook) if playbook is not None else Path(header["playbook"])
    if hashlib.sha256(module_path.read_bytes()).hexdigest() != header["playbook_sha256"]:
        raise LogError(f"{module_path}: not the playbook module the log was made with")
    brain = Brain(header["team"], header["player"], ExportedPlaybook(load_module(module_path)),
                  config_from_dict(header["config"]))  # fmt: skip
    differing = []
    first = ""
    for i, rec in enumerate(frames):
        try:
            again = _output(brain.step(_frame_input(rec["in"])))
        except Exception as exc:  # a damaged input is a difference, not a crash of replay
            again = {"error": str(exc)}
        if again != rec["out"]:
            differing.append(i)
            if not first:
                keys = [k for k in rec["out"] if again.get(k) != rec["out"][k]]
                first = f"frame {i}: {', '.join(keys) or 'error'} differ"
    return ReplayResult(len(frames), tuple(differing), first)
