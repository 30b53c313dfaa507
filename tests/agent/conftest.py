import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture(scope="session")
def exported_nbites(tmp_path_factory):
    """strategies/nbites2008.yaml exported, as the robot would get it."""
    from playbook.export import export_source
    from playbook.io import load

    path = "strategies/nbites2008.yaml"
    out = tmp_path_factory.mktemp("export") / "nbites2008.py"
    out.write_text(export_source(load(path), path))
    return out
