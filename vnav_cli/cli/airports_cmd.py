"""`vnav airports QUERY`: find airports by code, name or city (airportsdata)."""

from __future__ import annotations

import click

from vnav_cli.cli.numbers import WholeRange
from vnav_cli.cli.tables import echo_rows, table_or_tsv


@click.command()
@click.argument("query", nargs=-1, required=True)
@click.option(
    "-n",
    "--limit",
    type=WholeRange(min=1),
    default=20,
    show_default=True,
    help="Show at most this many airports.",
)
@table_or_tsv
def airports(query: tuple[str, ...], limit: int, fmt: str) -> None:
    """Find airports by ICAO or IATA code, name or city (from airportsdata).

    A code finds its airport first; otherwise every word must be in the name or the city
    (case, accents and punctuation ignored: paris-orly, tromso). Exit status 1 when nothing
    is found.

    \b
    Examples:
      vnav airports LFPG
      vnav airports cdg
      vnav airports los angeles
      vnav airports zurich --format tsv
    """
    from vnav_cli.airports import search_airports

    found, total = search_airports(" ".join(query), limit)
    if not found:
        from vnav_cli.cli.stdout import failing

        failing(1)
        click.echo(f"no airport matches {' '.join(query)!r}", err=True)
        raise SystemExit(1)
    headers = ["icao", "iata", "name", "city", "country", "lat (deg)", "lon (deg)", "elev (ft)"]
    rows = [
        [a.icao, a.iata, a.name, a.city, a.country, f"{a.lat_deg:.4f}", f"{a.lon_deg:.4f}",
         f"{a.elevation_ft:.0f}"]
        for a in found
    ]  # fmt: skip
    echo_rows(headers, rows, fmt, colalign=("left",) * 5 + ("right",) * 3)
    if total > len(found):  # (on standard error: the rows stay a table a program reads)
        click.echo(f"{len(found)} of {total} airports shown; -n {total} shows all", err=True)
