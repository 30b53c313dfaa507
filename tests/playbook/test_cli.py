from playbook import cli


def test_help_lists_every_declared_command(capsys):
    assert cli.main(["--help"]) == 0
    out = capsys.readouterr().out
    for name in ("validate", "show", "export", "schema", "import-helios"):
        assert name in out


def test_unknown_command_suggests_the_near_one(capsys):
    assert cli.main(["valdate"]) == 2
    assert "did you mean 'validate'" in capsys.readouterr().err


def test_no_arguments_is_a_usage_error(capsys):
    assert cli.main([]) == 2
    assert "usage: playbook" in capsys.readouterr().out
