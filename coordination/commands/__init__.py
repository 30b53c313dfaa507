"""Subcommands of the ``playbook`` command that ``coordination`` provides (registered in
``pyproject.toml``). Each module has a one-line ``SUMMARY`` and ``main(argv) -> int``; the
simulator is imported only inside ``main``."""
