"""``playbook`` subcommands of the agent package (registered in pyproject.toml)."""
