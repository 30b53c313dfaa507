"""Subcommands of the ``playbook`` command that the web layer provides (``playbook edit``).
Each module has a one-line ``SUMMARY`` and ``main(argv) -> int``; viser is imported only when
the command runs."""
