"""RouteFile.count(), which caps the worker pool (runner.pool_processes), sizes the chunks and is
the progress bar's total: a last line without a line end is a route too."""

from __future__ import annotations

from pathlib import Path

import pytest

from vnav_cli.batch.routes import RouteFile, Template
from vnav_cli.batch.runner import Plan, pool_processes

HEADER = "origin,destination,aircraft,weight_kg\n"
ROUTE = "CYUL,CYYZ,E190,45000"


@pytest.mark.parametrize(
    ("text", "routes"),
    [
        (HEADER + f"{ROUTE}\n{ROUTE}\n", 2),
        (HEADER + f"{ROUTE}\n{ROUTE}", 2),  # was 1: no line end after the last route
        (HEADER + ROUTE, 1),  # was 0
        (HEADER.rstrip("\n"), 0),
        (HEADER + f"{ROUTE}\r\n{ROUTE}\r\n", 2),
        (HEADER + f"{ROUTE}\r\n{ROUTE}", 2),
    ],
)
def test_count_counts_a_last_route_without_a_line_end(
    tmp_path: Path, text: str, routes: int
) -> None:
    path = tmp_path / "routes.csv"
    path.write_text(text, newline="")
    assert RouteFile(path, Template()).count() == routes


def test_the_pool_has_a_worker_for_each_chunk_of_a_file_without_a_final_line_end(
    tmp_path: Path,
) -> None:
    """Two routes of one chunk each and no line end after the second: one process was started
    (the count said 1 route), though two chunks were to cost."""
    path = tmp_path / "routes.csv"
    path.write_text(HEADER + f"{ROUTE}\n{ROUTE}")
    total = RouteFile(path, Template()).count()
    assert pool_processes(Plan(jobs=4, chunk_rows=1), total) == 2
