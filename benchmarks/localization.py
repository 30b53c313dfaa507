"""Localization, measured: the particle filter against the seed's EKF on one seeded route.

    python benchmarks/localization.py --seed S [--json OUT] [--observations rendered|model]
                                      [--seconds T] [--particles N] [--vision-hz H]

The same as ``playbook localize``, but on rendered camera frames through ``agent.vision`` by
default, as the issue's measurement asks (``--observations model`` for the fast seeded
observation model); see ``agent/commands/localize.py`` for what it measures.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from agent.commands.localize import main  # noqa: E402

if __name__ == "__main__":
    # argparse keeps the last --observations, so one given on the command line wins.
    sys.exit(main(["--observations", "rendered", *sys.argv[1:]]))
