"""ZMP preview control on the cart-table model (Kajita et al. 2003, with Katayama's integral
form): the CoM follows a zero-moment-point reference known ``frames`` steps ahead.

The cart-table: a cart of height ``z_c`` on a massless table; with state (position, velocity,
acceleration) per horizontal axis and the jerk as input, the table's ZMP is
``p = c - z_c / g * c''``. The optimal gains come from the discrete algebraic Riccati
equation of the system extended by the integrated ZMP error (``scipy.linalg``).

>>> ctl = PreviewController(dt=0.02, frames=60, com_height=0.31)
>>> ctl.gain_integral > 0 and ctl.preview_gains.shape
(60,)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import solve_discrete_are

GRAVITY = 9.81


@dataclass(frozen=True, eq=False)
class PreviewController:
    """Gains for one sampling period ``dt`` (s), ``frames`` preview samples and CoM height
    ``com_height`` (m). ``q_error`` weighs the ZMP error, ``r_jerk`` the input, as Kajita's
    1 and 1e-6."""

    dt: float
    frames: int
    com_height: float
    q_error: float = 1.0
    r_jerk: float = 1e-6
    a: np.ndarray = field(init=False)
    b: np.ndarray = field(init=False)
    c: np.ndarray = field(init=False)
    gain_integral: float = field(init=False)
    gain_state: np.ndarray = field(init=False)
    preview_gains: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        if not (self.dt > 0 and self.frames > 0 and self.com_height > 0):
            raise ValueError("dt, frames and com_height must be positive")
        dt = self.dt
        a = np.array([[1.0, dt, dt * dt / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
        b = np.array([[dt**3 / 6], [dt * dt / 2], [dt]])
        c = np.array([[1.0, 0.0, -self.com_height / GRAVITY]])
        a_aug = np.block([[np.eye(1), c @ a], [np.zeros((3, 1)), a]])
        b_aug = np.vstack([c @ b, b])
        q_aug = np.diag([self.q_error, 0.0, 0.0, 0.0])
        r = np.array([[self.r_jerk]])
        p = solve_discrete_are(a_aug, b_aug, q_aug, r)
        inv = np.linalg.inv(r + b_aug.T @ p @ b_aug)
        k = inv @ b_aug.T @ p @ a_aug
        closed = a_aug - b_aug @ k
        x = -closed.T @ p @ np.array([[1.0], [0.0], [0.0], [0.0]])
        gains = np.empty(self.frames)
        gains[0] = -k[0, 0]
        for j in range(1, self.frames):
            gains[j] = (inv @ b_aug.T @ x)[0, 0]
            x = closed.T @ x
        for name, value in (
            ("a", a),
            ("b", b[:, 0]),
            ("c", c[0]),
            ("gain_integral", float(k[0, 0])),
            ("gain_state", k[0, 1:].copy()),
            ("preview_gains", gains),
        ):
            object.__setattr__(self, name, value)


class CartTable:
    """The CoM state of both horizontal axes, driven by a ``PreviewController``.

    ``state`` is 3x2: rows position, velocity, acceleration; columns x, y (world frame).
    """

    def __init__(self, controller: PreviewController, start_xy: tuple[float, float]) -> None:
        self.ctl = controller
        self.state = np.zeros((3, 2))
        self.state[0] = start_xy
        self.error_sum = np.zeros(2)
        self.jerk = np.zeros(2)

    def zmp(self) -> np.ndarray:
        """The cart-table ZMP (x, y) of the current state."""
        return self.ctl.c @ self.state

    def step(self, reference: np.ndarray) -> None:
        """Advance one period. ``reference`` is the ZMP reference (frames+1) x 2 from the
        current sample on: row 0 now, rows 1.. the preview."""
        ctl = self.ctl
        self.error_sum += self.zmp() - reference[0]
        self.jerk = (
            -ctl.gain_integral * self.error_sum
            - ctl.gain_state @ self.state
            - ctl.preview_gains @ reference[1 : ctl.frames + 1]
        )
        self.state = ctl.a @ self.state + np.outer(ctl.b, self.jerk)

    def position_at(self, offset: float) -> np.ndarray:
        """The CoM (x, y) ``offset`` seconds from the end of the period just stepped
        (-dt <= offset <= 0): exact for the cart-table, whose jerk is constant over a period."""
        s, j = self.state, self.jerk
        return s[0] + s[1] * offset + s[2] * offset * offset / 2 + j * offset**3 / 6
