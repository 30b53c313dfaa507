"""The agent's loop: gather a frame's input from the body and the sockets, run the Brain,
hand its output to the body and the team socket, log both.

With a simulated world the body says how many team and GameController packets were sent to
this robot so far; the runner waits (up to ``wait_s``) until it holds them, so that frames run
in lockstep and a seed fixes the match. On a real body it takes whatever has arrived."""

from __future__ import annotations

import time

from agent.brain import Brain, FrameInput
from agent.comm.team_udp import Inbox, TeamUdp
from agent.platform.sim import WorldEnded


class Runner:
    def __init__(self, brain: Brain, platform, team: TeamUdp, gc: Inbox, *, log=None,
                 wait_s: float = 10.0, ended: tuple[type[BaseException], ...] = (),
                 returns=None, frame_delay_s: float = 0.0, perception=None) -> None:  # fmt: skip
        """``ended``: the body's exceptions that end the run (besides the world's end).
        ``returns``: a ``ReturnSender`` answering the GameController (on a real field).
        ``frame_delay_s``: each frame's answer is held back this long, to play a robot with a
        slow CPU (how a world copes with late agents). ``perception``: the agent's own
        perception (``agent.world.estimated.EstimatedPerception``), whose belief replaces the
        body's percept; its belief goes back to a body that takes it (``report_belief``)."""
        self.perception = perception
        self.returns = returns
        self.frame_delay_s = frame_delay_s
        self._ended = (WorldEnded, *ended)
        self.brain = brain
        self.platform = platform
        self.team = team
        self.gc = gc
        self.log = log
        self.wait_s = wait_s
        self.frames = 0

    def _packets(self, inbox: Inbox, expected: int | None) -> tuple[bytes, ...]:
        if expected is None:
            return tuple(inbox.receive_packets())
        return tuple(inbox.wait_packets(expected - inbox.received, self.wait_s))

    def step(self) -> bool:
        """One frame; False once the world has ended the match."""
        try:
            sensors = self.platform.sense()
        except self._ended:
            return False
        p = self.platform
        percept = sensors.percept
        if self.perception is not None:
            percept = self.perception.perceive(sensors)
        team = self._packets(self.team, getattr(p, "expected_team", None))
        gc = self._packets(self.gc, getattr(p, "expected_gc", None))
        inp = FrameInput(sensors.time_s, percept, team, gc, getattr(p, "may_send", None))
        out = self.brain.step(inp)
        if out.packet is not None:
            self.team.send(out.packet)
        if self.returns is not None:
            self.returns.maybe_send(inp.time_s, self.brain.perceived)
        if hasattr(p, "report"):
            p.report(out.decision, out.states, self.team.sent)
            if self.perception is not None and hasattr(p, "report_belief"):
                p.report_belief(self.perception.wire())
        if self.frame_delay_s > 0.0:
            time.sleep(self.frame_delay_s)
        try:
            p.act(out.motion, out.head)
        except self._ended:
            return False
        if self.log is not None:
            self.log.frame(inp, out)
        self.frames += 1
        return True

    def run(self, seconds: float | None = None) -> int:
        """Frames until the body or world ends (or ``seconds`` of wall time); how many ran."""
        end = None if seconds is None else time.monotonic() + seconds
        while self.step():
            if end is not None and time.monotonic() >= end:
                break
        return self.frames
