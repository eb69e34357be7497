"""vnav_cli.report."""
