"""How a robot's team brain decides: the settings of one team's robots.

``BrainConfig``'s tunable fields are the ``brain`` section of the parameter table
(``coordination.params``): add a parameter there and it is a field here, a scenario key, a
sweep parameter and a row of the docs. The CHASER thresholds come from the ``chaser`` section;
the DEFENDER thresholds and the chase-time model's settings are structured values kept here.
"""

from __future__ import annotations

from dataclasses import field

from coordination.chase_time import ChaseTimeParams, RobotConfig
from coordination.params import BY_NAME, config_class
from coordination.roles import DEFAULT_DEFENDER_THRESHOLDS, Thresholds
from coordination.send_policy import DEFAULT_POLICY, SendParams
from coordination.team_ball import TeamBallParams
from coordination.teammates import PredictionParams

DEFAULT_CHASER = Thresholds(
    epsilon=BY_NAME["epsilon"].default,  # type: ignore[arg-type]
    delta=BY_NAME["delta"].default,  # type: ignore[arg-type]
    lambda_=BY_NAME["lambda"].default,  # type: ignore[arg-type]
)

BrainConfig = config_class(
    "BrainConfig",
    "brain",
    __name__,
    "How a robot decides (a frozen dataclass made from the parameter table's brain section).\n\n"
    "    chaser_thresholds / defender_thresholds: the seed's thresholds for the CHASER and\n"
    "    DEFENDER decisions; robot / chase: the chase-time model's settings; send_policy,\n"
    "    send_rate_hz and send: when it sends (``coordination.send_policy``; the network\n"
    "    config names the policy and the rate); prediction: how the teammate model's\n"
    "    uncertainty grows; ball_fusion: the team ball's weights.",
    extra=(
        ("chaser_thresholds", Thresholds, field(default=DEFAULT_CHASER)),
        ("defender_thresholds", Thresholds, field(default=DEFAULT_DEFENDER_THRESHOLDS)),
        ("robot", RobotConfig, field(default_factory=RobotConfig)),
        ("chase", ChaseTimeParams, field(default_factory=ChaseTimeParams)),
        ("send_policy", str, field(default=DEFAULT_POLICY)),
        ("send_rate_hz", float, field(default=BY_NAME["send_rate_hz"].default)),
        ("send", SendParams, field(default_factory=SendParams)),
        ("prediction", PredictionParams, field(default_factory=PredictionParams)),
        ("ball_fusion", TeamBallParams, field(default_factory=TeamBallParams)),
    ),
)
