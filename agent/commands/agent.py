"""``playbook agent --team T --player N --playbook EXPORTED.py [--world HOST:PORT]``: one
robot's agent. The exported module (``playbook export`` output) is all it plays by: no YAML
is read. ``--world`` joins a simulated match (the simulator starts agents with it); without
it the body is a Nao V6 through LoLA (``--platform lola --socket PATH``; ``playbook
lola-emulator`` stands in for a robot).

Exit status: 0 when the match ended, 1 when the playbook module, the world or a port cannot
be used, 2 for a usage error.
"""

from __future__ import annotations

import argparse
import sys

from playbook.argtypes import host_port, real, whole
from playbook.commands import parse_or_exit_code

SUMMARY = "run one robot's agent (behaviour FSAs, team brain, GameController, team UDP)"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="playbook agent", description=SUMMARY)
    p.add_argument("--config", metavar="FILE",
                   help="a robot config of a deploy bundle (robots/player-N.json): team, "
                   "player, interface, ports, navigator, playbook")  # fmt: skip
    p.add_argument("--team", type=whole(0, 255, what="team number"))
    p.add_argument("--player", type=whole(1, 20, what="player number"))
    p.add_argument("--playbook", metavar="EXPORTED.py", help="the module 'playbook export' wrote")
    p.add_argument(
        "--world",
        type=host_port,
        metavar="HOST:PORT",
        help="join the simulated world listening there (the simulated body)",
    )
    p.add_argument(
        "--platform",
        choices=("sim", "lola"),
        default=None,
        help="the body: 'sim' with --world (the default then), 'lola' a Nao V6 "
        "through LoLA's socket (the default without --world)",
    )
    p.add_argument(
        "--socket",
        default=None,
        metavar="PATH",
        help="--platform lola: LoLA's Unix socket (default /tmp/robocup)",
    )
    p.add_argument(
        "--seconds",
        type=real(0.0, what="seconds", lo_open=True),
        help="stop after this much wall time (default: run until the body ends)",
    )
    p.add_argument("--send-rate", type=real(0.0, 100.0, what="Hz", lo_open=True), default=6.0,
                   help="--platform lola: team messages per second at most (6)")  # fmt: skip
    p.add_argument("--interface", default="127.0.0.1", help="address the UDP sockets bind")
    p.add_argument("--port-offset", type=whole(0, 50000, what="offset"), default=0)
    p.add_argument("--navigator", choices=("omni", "spin-walk-spin"), default="omni")
    p.add_argument("--walk", choices=("model", "zmp"), default="model",
                   help="in a simulated world: 'model' lets the world's walk model move the "
                   "robot; 'zmp' moves it by this agent's ZMP walk's own odometry")  # fmt: skip
    p.add_argument("--perception", choices=("model", "vision"), default="model",
                   help="in a simulated world: 'model' takes the world's perception model's "
                   "percept; 'vision' renders this robot's camera, runs vision and Monte Carlo "
                   "localization on it")  # fmt: skip
    p.add_argument("--camera-hz", type=real(0.0, 1000.0, what="Hz", lo_open=True), default=10.0,
                   help="--perception vision: camera frames per second (at most one per frame)")  # fmt: skip
    p.add_argument("--log", metavar="FILE", help="write a per-frame log (msgpack) to FILE")
    p.add_argument("--frame-delay-s", type=real(0.0, 10.0, what="seconds"), default=0.0,
                   help="with --world: hold each frame's answer back this long (a slow robot)")  # fmt: skip
    p.add_argument("--wait-s", type=real(0.0, what="seconds"), default=10.0,
                   help="with --world: how long to wait for packets the world announced")  # fmt: skip
    return p


def main(argv: list[str] | None = None) -> int:
    args = parse_or_exit_code(parser(), argv)
    if isinstance(args, int):
        return args
    from agent.playbook_module import ExportedPlaybook, ExportError, load_module

    if args.config is not None:
        from agent.bundle import read_config

        try:
            cfg = read_config(args.config)
        except ValueError as exc:
            print(f"playbook agent: {exc}", file=sys.stderr)
            return 1
        args.team, args.player, args.playbook = cfg["team"], cfg["player"], cfg["playbook"]
        args.interface, args.port_offset = cfg["interface"], cfg["port_offset"]
        args.navigator = cfg["navigator"]
    missing = [f"--{n}" for n in ("team", "player", "playbook") if getattr(args, n) is None]
    if missing:
        print(f"playbook agent: give {', '.join(missing)} (or --config FILE)", file=sys.stderr)
        return 2
    try:
        playbook = ExportedPlaybook(load_module(args.playbook))
    except ExportError as exc:
        print(f"playbook agent: {exc}", file=sys.stderr)
        return 1
    platform = args.platform or ("sim" if args.world is not None else "lola")
    if platform == "sim" and args.world is None:
        print("playbook agent: --platform sim needs --world HOST:PORT", file=sys.stderr)
        return 2
    if args.perception == "vision" and platform != "sim":
        print("playbook agent: --perception vision is for a simulated world (--world); on a "
              "Nao the cameras are not wired into the agent yet", file=sys.stderr)  # fmt: skip
        return 2
    try:
        if platform == "lola":
            return _on_lola(args, playbook)
        return _in_world(args, playbook)
    except (OSError, ConnectionError, ValueError) as exc:
        print(f"playbook agent: {exc}", file=sys.stderr)
        return 1


def _on_lola(args, playbook) -> int:
    """On a Nao: LoLA's socket for the body, the field network for the GameController and
    the team (broadcast on the team port)."""
    from agent.brain import AgentConfig, Brain
    from agent.comm.gamecontroller import GAMECONTROLLER_PORT
    from agent.comm.return_packets import ReturnSender
    from agent.comm.team_udp import Inbox, TeamUdp, TeamUdpConfig
    from agent.log import FrameLog
    from agent.platform.lola import LolaPlatform
    from agent.platform.lola_wire import DEFAULT_SOCKET, LolaError
    from agent.runner import Runner

    try:
        body = LolaPlatform(args.socket or DEFAULT_SOCKET)
    except LolaError as exc:
        print(f"playbook agent: LoLA: {exc}", file=sys.stderr)
        return 1
    team = TeamUdp(TeamUdpConfig(args.team, interface=args.interface, port_offset=args.port_offset))
    gc = Inbox(args.interface, GAMECONTROLLER_PORT + args.port_offset, broadcast=True)
    brain = Brain(args.team, args.player, playbook,
                  AgentConfig(navigator=args.navigator, send_rate_hz=args.send_rate))  # fmt: skip
    log = None
    if args.log:
        log = FrameLog(args.log, team=args.team, player=args.player, playbook=args.playbook,
                       config=brain.agent_config)  # fmt: skip
    returns = ReturnSender(args.team, args.player, gc, args.port_offset)
    try:
        runner = Runner(brain, body, team, gc, log=log, ended=(LolaError,), returns=returns)
        frames = runner.run(args.seconds)
    finally:
        if log is not None:
            log.close()
        returns.close()
        body.close()
        team.close()
        gc.close()
    print(f"playbook agent: {frames} frames; LoLA: {body.stats.report()}", file=sys.stderr)
    return 0


def _in_world(args, playbook) -> int:
    from agent.brain import AgentConfig, Brain
    from agent.comm.team_udp import Inbox, TeamUdp, TeamUdpConfig
    from agent.log import FrameLog, config_from_dict
    from agent.platform.sim import SimPlatform
    from agent.runner import Runner

    team = TeamUdp(TeamUdpConfig(args.team, interface=args.interface, port=0))
    gc = Inbox(args.interface, 0)
    walk = None
    if args.walk == "zmp":
        from agent.motion.odometer import WalkOdometer

        walk = WalkOdometer()
    platform = SimPlatform(*args.world, team=args.team, player=args.player,
                           team_port=team.port, gc_port=gc.port, walk=walk)  # fmt: skip
    c = platform.config
    config = config_from_dict({"brain": c["brain"], "navigator": args.navigator,
                               "send_rate_hz": c["send_rate_hz"]})  # fmt: skip
    relay = tuple(c["relay"])
    team.destination = (str(relay[0]), int(relay[1]))
    brain = Brain(args.team, args.player, playbook, AgentConfig(
        brain=config.brain, navigator=args.navigator, send_rate_hz=config.send_rate_hz))  # fmt: skip
    log = None
    if args.log:
        log = FrameLog(args.log, team=args.team, player=args.player, playbook=args.playbook,
                       config=brain.agent_config)  # fmt: skip
    perception = None
    if args.perception == "vision":
        perception = _own_perception(args, platform, playbook)
    try:
        Runner(brain, platform, team, gc, log=log, wait_s=args.wait_s,
               frame_delay_s=args.frame_delay_s, perception=perception).run(args.seconds)  # fmt: skip
    finally:
        if log is not None:
            log.close()
        platform.close()
        team.close()
        gc.close()
    return 0


def _own_perception(args, platform, playbook):
    """The robot's camera on the simulated body and vision with the world model behind it,
    seeded by the world (so a match's seed fixes the images' noise and the particles)."""
    import numpy as np

    from agent.platform.sim_camera import SimCamera
    from agent.world.estimated import EstimatedPerception

    c = platform.config
    camera_rng, mcl_rng = (
        np.random.default_rng(s) for s in np.random.SeedSequence(c.get("seed", 0)).spawn(2)
    )  # fmt: skip
    stride = max(1, round(float(c["decision_hz"]) / args.camera_hz))
    platform.camera = SimCamera(playbook.field, int(c.get("side", 0)), stride=stride,
                                rng=camera_rng)  # fmt: skip
    perception = EstimatedPerception(platform.camera, mcl_rng,
                                     goalie=playbook.goalie_number == args.player)  # fmt: skip
    platform.on_look = perception.perceive  # see as soon as the world shows the scene
    return perception
