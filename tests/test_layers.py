"""The house rule of DESIGN.md: imports point down only (web -> agent -> coordination ->
playbook); inside coordination, the pure team-play floor (the brain included) never imports the
simulator floor (coordination.sim) nor the physics engine; the simulator never imports agent."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("playbook", "coordination", "agent", "web")
ALLOWED = {
    "playbook": set(),
    "coordination": {"playbook"},
    "agent": {"playbook", "coordination"},
    "web": {"playbook", "coordination", "agent"},
}


def imported_top_levels(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def modules_of(package: str) -> list[Path]:
    return sorted((ROOT / package).rglob("*.py"))


@pytest.mark.parametrize("package", PACKAGES)
def test_imports_point_down(package):
    bad = []
    for path in modules_of(package):
        upper = (imported_top_levels(path) & set(PACKAGES)) - ALLOWED[package] - {package}
        if upper:
            bad.append(f"{path.relative_to(ROOT)} imports {sorted(upper)}")
    assert bad == []


def test_pure_coordination_does_not_import_pymunk():
    bad = [
        str(p.relative_to(ROOT))
        for p in modules_of("coordination")
        if "sim" not in p.relative_to(ROOT / "coordination").parts
        and "commands" not in p.relative_to(ROOT / "coordination").parts
        and "pymunk" in imported_top_levels(p)
    ]
    assert bad == []


def loaded_by(modules: str, tops: tuple[str, ...], prefixes: tuple[str, ...] = ()) -> list[str]:
    """The modules a fresh interpreter holds after importing ``modules`` whose top level is one
    of ``tops`` or whose name starts with one of ``prefixes``."""
    code = (
        f"import sys, {modules};"
        f"print(sorted(m for m in sys.modules if m.split('.')[0] in {tops!r} "
        f"or m.startswith({prefixes!r})))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return ast.literal_eval(out.stdout)


def test_importing_playbook_and_its_cli_loads_no_upper_layer():
    tops = ("coordination", "agent", "web", "viser", "pymunk")
    assert loaded_by("playbook, playbook.cli, playbook.evaluate", tops) == []


def imported_modules(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
            names |= {f"{node.module}.{a.name}" for a in node.names}
    return names


def pure_team_play() -> list[Path]:
    """coordination's modules outside the simulator floor and the commands."""
    return [
        p
        for p in modules_of("coordination")
        if not {"sim", "commands"} & set(p.relative_to(ROOT / "coordination").parts)
    ]


def test_pure_team_play_never_imports_the_simulator():
    bad = [
        f"{p.relative_to(ROOT)} imports {sorted(m for m in imported_modules(p) if m.startswith('coordination.sim'))}"
        for p in pure_team_play()
        if any(
            m == "coordination.sim" or m.startswith("coordination.sim.")
            for m in imported_modules(p)
        )
    ]
    assert bad == []


def test_the_brain_is_on_the_pure_floor():
    assert (ROOT / "coordination" / "brain" / "__init__.py") in pure_team_play()


def test_the_simulator_never_imports_agent_or_web():
    sim = sorted((ROOT / "coordination" / "sim").rglob("*.py"))
    bad = [str(p.relative_to(ROOT)) for p in sim if imported_top_levels(p) & {"agent", "web"}]
    assert sim and bad == []


def test_importing_the_brain_loads_no_simulator_agent_or_web():
    tops = ("agent", "web", "viser", "pymunk")
    assert loaded_by("coordination.brain", tops, ("coordination.sim",)) == []
