"""vnav_cli.engine."""
