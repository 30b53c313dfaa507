"""Subcommands of the ``playbook`` command that the base layer provides. Each module has a
one-line ``SUMMARY`` and ``main(argv) -> int``; heavy imports stay inside ``main``."""
