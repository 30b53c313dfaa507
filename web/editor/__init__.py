"""The field editor: the playbook being edited (``state``: the round-trip ``document``, undo
``history``, ``storage``), and the panels and field views that edit it (``tree``, ``files``,
``model_view`` with its ``handles``, ``drag`` and ``quick`` edits, ``preview``)."""
