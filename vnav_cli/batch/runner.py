"""Schedule a batch: routes read lazily in chunks, costed in process, in a process pool or on a
Dask cluster with a bounded number of chunks in flight, results handed on in input order.

A chunk holds routes of one aircraft (the engine costs a chunk's flights of one aircraft together,
and a large group much faster per flight than a small one): routes wait in one queue per aircraft
until a chunk's worth is there, or until WAIT_CHUNKS chunks' worth of later routes have been read,
and their results are put back in input order before they are written.

Memory stays flat in the number of routes: at most `in_flight` chunks, the routes waiting (less
than WAIT_CHUNKS chunks' worth) and the results waiting for an earlier route's exist at once,
whatever the length of the route file.
"""

from __future__ import annotations

import contextlib
import gc
import itertools
import socket
import threading
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Protocol
from urllib.parse import urlsplit

from vnav_cli.batch.costing import BatchJob, cost_chunk, warm
from vnav_cli.batch.memory import keep_freed_memory
from vnav_cli.batch.output import Tally, format_rows
from vnav_cli.batch.routes import BatchError, RouteRow

#: Routes per chunk (of one aircraft). The engine costs them together, on arrays, much faster per
#: flight than a few (0.31 ms a flight in groups of 200, 0.19 in groups of 1,000 to 4,000), so a
#: chunk holds at least MIN_CHUNK_ROWS unless each worker's share is smaller; and up to
#: MAX_CHUNK_ROWS (no faster beyond, and more memory: a worker's peak grows with its group), so
#: that each worker has CHUNKS_PER_WORKER chunks to keep busy.
MIN_CHUNK_ROWS, MAX_CHUNK_ROWS = 500, 2000
CHUNKS_PER_WORKER = 3
#: Through a weather field, up to MAX_FIELD_CHUNK_ROWS: every band and leg samples the field for
#: the chunk's flights at once, some seventy numpy calls whatever their number, and twice the
#: flights a call halve that share. 100,000 routes through the benchmark's field
#: (benchmarks/bench_batch.py --weather) took 12-17 % less CPU in chunks of 4,000 than of 2,000
#: (none less in chunks of 8,000), for a worker's peak of 350 MiB, not 250; in still air no less
#: (8.7-9.3 s against 8.9-9.7, 2026-12-25), so there the chunks and their memory stay as they
#: were. With --phases (ten or so output rows a flight) they stay at MAX_CHUNK_ROWS too.
MAX_FIELD_CHUNK_ROWS = 4000
#: Routes per chunk at most with --optimize: a route's search costs some thousand candidates,
#: a stage of every route of a chunk in one batch (about 8 MB a route at the peak, so 64
#: routes hold some 500 MiB), and a chunk of a few dozen routes already costs each stage of
#: one aircraft in a batch large enough that a flight costs about what it costs in a larger one.
MAX_OPTIMIZE_CHUNK_ROWS = 64
#: Chunks in flight per worker: one being costed, one waiting, so that no worker idles.
IN_FLIGHT_PER_WORKER = 2
#: A route waits for its aircraft's chunk to fill while fewer than this many chunks' worth of
#: later routes have been read; then its queue goes as it is (a rare aircraft holds up no one).
WAIT_CHUNKS = 6
#: How long to try to reach a Dask scheduler before giving up (s): a scheduler that answers does
#: so in well under a second, even across a network; Dask's own default is 30 s.
DASK_CONNECT_TIMEOUT_S = 5.0
#: The Dask protocols a scheduler is reached by from another machine (an address without one
#: is tcp://), and what --scheduler's message says is allowed.
DASK_SCHEMES = ("tcp", "tls", "ws", "wss")
#: How long stopping a local pool waits for a terminated worker, then for its manager thread (s):
#: each takes well under a second; the bound only keeps a Ctrl-C from waiting for ever.
STOP_WAIT_S = 10.0
DASK_ADDRESS = "tcp://HOST:PORT (or tls://, ws://, wss://), e.g. tcp://scheduler.example:8786"


class _Future(Protocol):
    def result(self) -> Any: ...

    def cancel(self) -> Any: ...


Submit = Callable[[list[RouteRow]], _Future]
#: What a chunk gives back for each of its routes: its output text, its status ("ok", "error";
#: None: no output row, as a flight without phases has with --phases) and its error.
Outcome = tuple[str, str | None, str | None]


@dataclass(frozen=True)
class Plan:
    """How to run a batch: in process (jobs 1), a local pool of `jobs` processes, or Dask."""

    jobs: int = 1
    scheduler: str | None = None
    chunk_rows: int | None = None  # None: from the route count and the workers


def chunk_rows_for(routes: int, workers: int, most: int = MAX_CHUNK_ROWS) -> int:
    """Routes per chunk for a batch of about `routes` on `workers` (a few chunks each), at most
    `most`."""
    per_worker = -(-max(routes, 1) // max(1, workers))
    share = -(-per_worker // CHUNKS_PER_WORKER)
    return min(most, max(min(MIN_CHUNK_ROWS, per_worker), share))


def most_chunk_rows(job: BatchJob) -> int:
    """The largest chunk for a batch's routes: MAX_FIELD_CHUNK_ROWS when they fly through a
    weather field (--weather, or a template's or a column's `weather`) and write one row each."""
    field = "weather" in job.template.values or "weather" in job.columns
    return MAX_FIELD_CHUNK_ROWS if field and not job.phases else MAX_CHUNK_ROWS


def pool_processes(
    plan: Plan, routes: int | None, optimize: bool = False, most: int = MAX_CHUNK_ROWS
) -> int:
    """The processes worth starting for about `routes` (None: not known): plan.jobs, but no
    more than the chunks the routes make (--jobs 256 over 2 routes: 2); `most`: the largest
    chunk (most_chunk_rows)."""
    if routes is None:
        return plan.jobs
    size = plan.chunk_rows or chunk_rows_for(routes, min(plan.jobs, max(1, routes)), most)
    if optimize and not plan.chunk_rows:
        size = min(size, MAX_OPTIMIZE_CHUNK_ROWS)
    return max(1, min(plan.jobs, -(-routes // size)))


def chunks(rows: Iterable[RouteRow], size: int, skip: int = 0) -> Iterator[list[RouteRow]]:
    """The rows in lists of `size`, after the first `skip` (routes a resumed run already has)."""
    it = itertools.islice(iter(rows), skip, None)
    while chunk := list(itertools.islice(it, size)):
        yield chunk


def aircraft_chunks(
    rows: Iterable[RouteRow], size: int, default: Any, skip: int = 0, wait: int = WAIT_CHUNKS
) -> Iterator[tuple[list[int], list[RouteRow]]]:
    """(positions, rows) of chunks of up to `size` routes that give the same aircraft value (or
    take the template's, `default`), after the first `skip`; a route's queue goes once it is
    full, or when `wait` chunks' worth of routes were read after the route, or at the end."""
    queues: dict[Any, tuple[list[int], list[RouteRow]]] = {}
    oldest: deque[tuple[int, Any]] = deque()  # (position, queue) of each queue's first route
    for position, row in enumerate(itertools.islice(iter(rows), skip, None)):
        key = _aircraft_key(row, default)
        queue = queues.get(key)
        if queue is None:
            queue = queues[key] = ([], [])
            oldest.append((position, key))
        queue[0].append(position)
        queue[1].append(row)
        if len(queue[1]) >= size:
            yield queues.pop(key)
        while oldest and (oldest[0][1] not in queues or queues[oldest[0][1]][0][0] != oldest[0][0]):
            oldest.popleft()  # that queue went (and may have started again later)
        if oldest and position - oldest[0][0] >= wait * size:
            yield queues.pop(oldest.popleft()[1])
    for _, key in oldest:
        if key in queues:
            yield queues.pop(key)


def _aircraft_key(row: RouteRow, default: Any) -> Any:
    value = row.given.get("aircraft", default)
    value = getattr(value, "value", value)  # a YAML route's node
    return value if isinstance(value, str) else None


def _ordered(
    submit: Callable[[Any], _Future], work: Iterable[Any], in_flight: int
) -> Iterator[tuple[Any, Any]]:
    """(chunk, result) in submission order, with at most in_flight chunks submitted and pending."""
    pending: deque[tuple[Any, _Future]] = deque()
    try:
        for chunk in work:
            pending.append((chunk, submit(chunk)))
            if len(pending) >= in_flight:
                done, future = pending.popleft()
                yield done, _result(future)
        while pending:
            done, future = pending.popleft()
            yield done, _result(future)
    finally:
        for _, future in pending:
            future.cancel()


def _result(future: _Future) -> Any:
    try:
        return future.result()
    except BatchError:
        raise
    except Exception as exc:  # a worker died, or the cluster lost it: no row to put it in
        raise BatchError(f"a worker failed: {type(exc).__name__}: {exc}") from exc


class _Inline:
    """Costs each chunk when its result is asked for, in this process."""

    def __init__(self, job: BatchJob, fmt: str) -> None:
        self.job, self.fmt = job, fmt

    def submit(self, chunk: list[RouteRow]) -> _Future:
        return _Deferred(lambda: formatted_chunk(chunk, self.job, self.fmt))


class _Deferred:
    def __init__(self, call: Callable[[], Any]) -> None:
        self.call = call

    def result(self) -> Any:
        return self.call()

    def cancel(self) -> bool:
        return True


def scheduler_host_port(address: str) -> tuple[str, int]:
    """The host and port of a Dask scheduler's address (BatchError naming --scheduler for
    what is not one: Dask would retry it until its timeout, then fail with a traceback)."""
    scheme, sep, rest = address.partition("://")
    if not sep:
        scheme, rest = "tcp", address
    try:
        parts = urlsplit(f"//{rest}")
        host, port = parts.hostname, parts.port
        # (a user, a query or a fragment is no part of a Dask address: Dask would try it as it
        # is; port 0 is no port a scheduler listens on)
        extra = parts.username is not None or parts.query or parts.fragment or "?" in rest
    except ValueError:
        host = port = None
        extra = True
    if scheme.lower() not in DASK_SCHEMES or not host or not port or parts.path or extra:
        raise BatchError(
            f"--scheduler: {address!r} is not a Dask scheduler address; give {DASK_ADDRESS}"
        )
    return host, port


def dask_client(address: str) -> Any:
    """A Dask client connected to the scheduler at `address`, or BatchError naming --scheduler:
    within DASK_CONNECT_TIMEOUT_S, and at once when nothing listens there (Dask would retry
    until its timeout, as for a scheduler that is starting)."""
    host, port = scheduler_host_port(address)
    try:
        from distributed import Client
    except ImportError:
        raise BatchError(
            "--scheduler needs Dask: pip install 'vnav-cli[dask]' (dask[distributed])"
        ) from None
    try:
        socket.create_connection((host, port), timeout=DASK_CONNECT_TIMEOUT_S).close()
    except TimeoutError:
        failed = f"no answer within {DASK_CONNECT_TIMEOUT_S:g} s"
    except socket.gaierror as exc:
        failed = f"unknown host {host}: {exc.strerror or exc}"
    except OSError as exc:
        failed = exc.strerror or str(exc)
    else:
        client, failed = _client_within(Client, address, DASK_CONNECT_TIMEOUT_S)
        if client is not None:
            return client
    raise BatchError(
        f"--scheduler {address}: cannot reach the Dask scheduler ({failed}); is a Dask "
        "scheduler running there?"
    )


def _client_within(make: Any, address: str, timeout_s: float) -> tuple[Any, str]:
    """(a client connected within about timeout_s, "") or (None, why not).

    Dask bounds its connection attempts by the timeout, but not the handshake that follows: a
    server that accepts the connection and says nothing (not a Dask scheduler) would hold the
    client's constructor for ever. It is left waiting in a daemon thread, which ends with vnav.
    """
    out: dict[str, Any] = {}

    def connect() -> None:
        try:
            out["client"] = make(address, timeout=timeout_s, set_as_default=False)
        except Exception as exc:  # a server that is no Dask scheduler, TLS not configured
            why = str(exc).splitlines()[0][:200] if str(exc) else type(exc).__name__
            out["failed"] = f"it answers, but Dask's handshake failed: {why}"
        # The half-made client, which the exception's traceback held, goes now, while its
        # event loop runs: at Python's exit its close() would wait twice the timeout for it.
        gc.collect()

    thread = threading.Thread(target=connect, name="vnav-dask-connect", daemon=True)
    thread.start()
    thread.join(timeout_s + 1.0)
    if "client" in out:
        return out["client"], ""
    return None, out.get("failed", f"it answers, but no Dask handshake within {timeout_s:g} s")


@contextmanager
def dask_connection(address: str) -> Iterator[Any]:
    """A Dask client for a batch, closed on leaving (the cluster stays up: only the client
    goes)."""
    client = dask_client(address)
    try:
        yield client
    finally:
        client.close()


def run(
    rows: Iterable[RouteRow],
    job: BatchJob,
    fmt: str,
    write: Callable[[str], None],
    plan: Plan = Plan(),
    skip: int = 0,
    tally: Tally | None = None,
    progress: Callable[[int], None] | None = None,
    total: int | None = None,
    client: Any = None,
) -> Tally:
    """Cost every route after the first `skip` and write their rows in input order.

    `progress` is called with the number of routes written so far after each chunk; `total`, about
    how many routes there are, sizes the chunks when the plan does not; `client`, a Dask client
    connected to plan.scheduler already (dask_connection), else one is connected here.
    """
    tally = tally if tally is not None else Tally()
    done = skip
    remaining = None if total is None else max(0, total - skip)
    most = most_chunk_rows(job)
    processes = pool_processes(plan, remaining, job.optimize is not None, most)
    with _executor(job, plan, fmt, client, processes) as (submit, workers):
        if plan.chunk_rows:
            size = plan.chunk_rows
        else:
            size = most if total is None else chunk_rows_for(total - skip, workers, most)
            if job.optimize is not None:
                size = min(size, MAX_OPTIMIZE_CHUNK_ROWS)
        inline = plan.scheduler is None and plan.jobs <= 1
        in_flight = 1 if inline else IN_FLIGHT_PER_WORKER * workers
        work = aircraft_chunks(rows, size, job.template.values.get("aircraft"), skip)
        waiting: dict[int, tuple[RouteRow, Outcome]] = {}  # by position, for an earlier route
        written = 0
        for (positions, chunk), outcomes in _ordered(lambda work: submit(work[1]), work, in_flight):
            waiting.update(zip(positions, zip(chunk, outcomes, strict=True), strict=True))
            texts = []
            while written in waiting:
                row, (text, status, error) = waiting.pop(written)
                texts.append(text)
                if status is not None:
                    tally.count(row.row, status, error)
                written += 1
            if texts:
                write("".join(texts))
                done += len(texts)
                if progress is not None:
                    progress(done)
    return tally


def formatted_chunk(rows: list[RouteRow], job: BatchJob, fmt: str) -> list[Outcome]:
    """What a worker sends back for a chunk: each route's output text (one line, or one a
    phase) and status (text pickles far faster than rows of values, and the main process only
    writes it)."""
    with _collector_paused():
        out_rows = cost_chunk(rows, job)
        text = format_rows(out_rows, fmt)
    lines = text.split("\n")  # every record is one line (format_rows escapes line breaks)
    outcomes: list[Outcome] = []
    start = 0
    for row in rows:
        end = start
        while end < len(out_rows) and out_rows[end]["row"] == row.row:
            end += 1
        if end == start:
            outcomes.append(("", None, None))
            continue
        text = "".join(line + "\n" for line in lines[start:end])
        outcomes.append((text, out_rows[start]["status"], out_rows[start]["error"]))
        start = end
    return outcomes


@contextmanager
def _collector_paused() -> Iterator[None]:
    """Python's cyclic garbage collector paused while a chunk is costed, and as it was after.

    A chunk makes containers by the thousand that live until it ends (plans, result rows), and
    every few hundred of them set off a collection that walks them all again: some 4-9 % of a
    chunk's time (gc.callbacks, 2,500-route chunks). Costing makes no reference cycle that must
    go before the chunk ends; whatever cycle it leaves is collected after it.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def _pool_worker(job: BatchJob) -> None:
    """Start a local worker: Ctrl-C is the main process's to handle, and SIGTERM ends it at once
    (as the pool's terminate() sends it; the main process's own handler, which a forked worker
    inherits, is not the worker's), then load what it needs. What it loaded stays as long as
    the worker, so the collector is told not to walk it again (gc.freeze)."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):  # (held while it was forked: _sigint_held)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    keep_freed_memory()  # (a forked worker has it from the main process already)
    warm(job)
    gc.freeze()


@contextmanager
def _sigint_held() -> Iterator[None]:
    """Within: SIGINT held back (blocked) in this thread, as the pool forks its workers, which
    start with it blocked until _pool_worker ignores it: a Ctrl-C at that moment reached a
    worker still running this process's handler, which printed 'Process ForkProcess-2:' and a
    traceback. This process gets the Ctrl-C on leaving. (Where signal masks are not, nothing.)"""
    import signal

    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


@contextmanager
def _executor(
    job: BatchJob, plan: Plan, fmt: str, client: Any = None, processes: int | None = None
) -> Iterator[tuple[Submit, int]]:
    """(submit, workers) for the plan's way of costing, cleaned up on leaving (`client`: the Dask
    client of plan.scheduler, when connected already; its caller closes it; `processes`: the
    size of a local pool, at most plan.jobs, which it is by default)."""
    if plan.scheduler is not None:
        with contextlib.ExitStack() as stack:
            if client is None:
                client = stack.enter_context(dask_connection(plan.scheduler))
            workers = max(1, sum(client.nthreads().values()))

            def submit_dask(chunk: list[RouteRow]) -> _Future:
                future: _Future = client.submit(formatted_chunk, chunk, job, fmt, pure=False)
                return future

            yield submit_dask, workers
        return
    keep_freed_memory()  # (this process's, which a pool's forked workers inherit; not Dask's)
    if plan.jobs <= 1:
        yield _Inline(job, fmt).submit, 1
        return
    from concurrent.futures import ProcessPoolExecutor

    processes = plan.jobs if processes is None else min(processes, plan.jobs)
    pool = ProcessPoolExecutor(max_workers=processes, initializer=_pool_worker, initargs=(job,))

    def submit_local(chunk: list[RouteRow]) -> _Future:
        return _PoolFuture(pool.submit(formatted_chunk, chunk, job, fmt))

    try:
        # Start the workers now (a pool forks them at its first task): they load what they need
        # while this process reads the routes of the first chunk. (Inside the try: a Ctrl-C or
        # SIGTERM while they start must terminate them too.)
        with _sigint_held():
            pool.submit(int)
        yield submit_local, processes
    except BaseException:
        _stop_pool(pool)  # interrupted or failed: finish no chunk
        raise
    pool.shutdown(wait=True)


class _PoolFuture:
    """A process pool's future whose queued chunk is dropped by the pool's shutdown, not here.

    Cancelling from this thread races with the pool's manager thread, which then fails setting
    the result of a cancelled future (InvalidStateError) and leaves the pool's cleanup undone.
    """

    def __init__(self, future: Any) -> None:
        self.future = future

    def result(self) -> Any:
        return self.future.result()

    def cancel(self) -> bool:
        return False


def _stop_pool(pool: Any) -> None:
    """Stop a process pool now: its queued chunks dropped, its workers terminated.

    shutdown(wait=False) alone can leave a worker that is still starting (loading its PDB) or
    blocked on the task queue, and Python's exit then waits for it forever (about one Ctrl-C in
    ten during start-up); terminating the workers lets the pool's manager thread end.
    `_processes` is the pool's own table of workers and `_executor_manager_thread` its manager
    thread (CPython 3.9 and later); without them, shutdown is all there is.
    """
    processes = list((getattr(pool, "_processes", None) or {}).values())
    manager = getattr(pool, "_executor_manager_thread", None)
    results = getattr(pool, "_result_queue", None)
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        with contextlib.suppress(Exception):
            process.terminate()
    for process in processes:
        with contextlib.suppress(Exception):
            process.join(STOP_WAIT_S)
            if process.is_alive():
                process.kill()
                process.join(STOP_WAIT_S)
    # A worker terminated while it sent a chunk's results leaves the manager thread reading
    # the rest for ever: this process's end of the result pipe, which it never writes to, is
    # closed, so that the thread reads the end of the pipe instead, and ends.
    with contextlib.suppress(Exception):
        results._writer.close()  # type: ignore[union-attr]
    # With its workers gone, the manager thread ends at once, closing its wake-up pipe; waiting
    # for it here keeps it from racing Python's exit, which writes to that pipe to wake it and
    # printed 'Exception ignored ... OSError: [Errno 9] Bad file descriptor' when the thread
    # closed it meanwhile. (The shutdown above drops the pool's reference to the thread: a
    # second shutdown(wait=True) would wait for nothing.)
    if manager is not None:
        with contextlib.suppress(RuntimeError):  # (a Ctrl-C within its start(): not started)
            manager.join(STOP_WAIT_S)
