"""Export a playbook as one standalone Python module (standard library only) that a robot
imports: ``export_source(pb, source_name)`` returns its text, ``playbook export`` writes it."""

from playbook.export.codegen import export_source

__all__ = ["export_source"]
