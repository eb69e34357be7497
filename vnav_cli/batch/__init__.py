"""Batch runs: cost a list of routes (CSV or YAML) into one results file, streamed, in order."""
