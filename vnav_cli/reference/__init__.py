"""vnav_cli.reference."""
