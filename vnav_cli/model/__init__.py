"""vnav_cli.model."""
