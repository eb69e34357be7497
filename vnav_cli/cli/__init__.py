"""vnav_cli.cli."""
