"""plan_from_mapping validates a mapping exactly as parse_plan validates a file."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest
import yaml

from vnav_cli.errors import FlightPlanError
from vnav_cli.plan import compose_plan_yaml, parse_plan, plan_from_mapping

ROOT = Path(__file__).resolve().parents[2]
PLANS = sorted((ROOT / "flightplans").glob("*.yaml"))


@pytest.mark.parametrize("path", PLANS, ids=lambda p: p.stem)
def test_same_plan_as_the_file(path: Path) -> None:
    text = path.read_text(encoding="utf-8")
    from_file, pdb_file = parse_plan(text, str(path))
    nodes = compose_plan_yaml(text, str(path)).value
    from_nodes, pdb_nodes = plan_from_mapping(nodes, str(path))
    assert from_nodes == from_file and pdb_nodes is pdb_file
    # plain values (a batch row's): the same plan, every line the row's
    from_values, _ = plan_from_mapping(yaml.safe_load(text), str(path), line=3)
    steps = tuple(dataclasses.replace(s, line=3) for s in from_file.step_climbs)
    assert from_values == dataclasses.replace(from_file, step_climbs=steps)


def test_errors_name_the_given_line() -> None:
    mapping = {"aircraft": "E190", "origin": "CYUL", "destination": "CYVR", "weight_kg": 60000}
    with pytest.raises(FlightPlanError) as caught:
        plan_from_mapping(mapping, "routes.csv", line=17)
    assert str(caught.value) == (
        "routes.csv:17: weight_kg: 60000 is above the aircraft's MTOW 50300 kg"
    )
    with pytest.raises(FlightPlanError, match=r"^routes.csv:4: cruise_alt: unknown key"):
        plan_from_mapping({**mapping, "cruise_alt": 1}, "routes.csv", line=4)


def test_nodes_keep_their_own_lines() -> None:
    root = compose_plan_yaml(
        "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\ncruise_mach: 2\n", "p"
    )
    with pytest.raises(FlightPlanError, match=r"^routes.yaml:5: cruise_mach: 2 is above"):
        plan_from_mapping(root.value, "routes.yaml", line=1)


def test_chunk_sizes() -> None:
    from vnav_cli.batch.runner import chunk_rows_for

    # each worker's share in one chunk when small, else a third of it within 500..2,000
    assert chunk_rows_for(10, 2) == 5
    assert chunk_rows_for(1000, 2) == 500
    assert chunk_rows_for(10000, 2) == 1667
    assert chunk_rows_for(10**6, 16) == 2000
    assert chunk_rows_for(0, 4) == 1
    assert chunk_rows_for(10**6, 16, most=4000) == 4000


def test_routes_through_a_field_go_in_larger_chunks_when_they_write_one_row_each() -> None:
    from vnav_cli.batch.costing import BatchJob
    from vnav_cli.batch.routes import Template
    from vnav_cli.batch.runner import MAX_CHUNK_ROWS, MAX_FIELD_CHUNK_ROWS, most_chunk_rows

    assert MAX_FIELD_CHUNK_ROWS > MAX_CHUNK_ROWS
    weather = Template(values={"weather": "/data/era5.nc"})  # as --weather sets it
    assert most_chunk_rows(BatchJob("r.csv", "csv", ("aircraft",))) == MAX_CHUNK_ROWS
    assert most_chunk_rows(BatchJob("r.csv", "csv", ("aircraft",), weather)) == 4000
    assert most_chunk_rows(BatchJob("r.csv", "csv", ("aircraft", "weather"))) == 4000
    phases = BatchJob("r.csv", "csv", ("aircraft",), weather, phases=True)
    assert most_chunk_rows(phases) == MAX_CHUNK_ROWS


def test_a_batch_through_a_field_is_run_in_the_larger_chunks(monkeypatch: Any) -> None:
    """runner.run sizes its chunks by most_chunk_rows: 4,000 routes through a field, 2,000 in
    still air (each chunk's costing replaced by a record of its size)."""
    from vnav_cli.batch import runner
    from vnav_cli.batch.costing import BatchJob
    from vnav_cli.batch.routes import RouteRow, Template

    sizes: list[int] = []

    def record(rows: list[RouteRow], job: BatchJob, fmt: str) -> list[Any]:
        sizes.append(len(rows))
        return [("", "ok", None)] * len(rows)

    monkeypatch.setattr(runner, "formatted_chunk", record)
    rows = [RouteRow(k, k + 1, {"aircraft": "E190"}, {}) for k in range(1, 12001)]
    for template, largest in ((Template(values={"weather": "/f.nc"}), 4000), (Template(), 2000)):
        sizes.clear()
        job = BatchJob("r.csv", "csv", ("aircraft",), template)
        runner.run(rows, job, "csv", lambda text: None, total=len(rows))
        assert sizes == [largest] * (12000 // largest)
