"""`python -m vnav_cli` runs the command line."""

from vnav_cli.cli.main import main

main()
