"""A batch worker's heap: freed memory kept for the next chunk's arrays, not handed back.

A chunk makes and drops arrays of 0.1-30 MB by the thousand (a column of rows for 2,000
flights, a stage of candidates). glibc's malloc serves each above its mmap threshold (128 KiB
at first, raised as such blocks are freed, to 32 MiB at most) with fresh pages from the kernel
and returns the heap's free top above its trim threshold: every page of such an array is then
faulted in, and zeroed by the kernel, again for the next one. 100 routes through
`vnav batch --optimize` (benchmarks/bench_optimize.py's list, 2 processes) made some 460,000
minor page faults, 1.5-1.8 s of system CPU beside 10-12 s of user; with the thresholds below,
some 196,000 and 0.8-0.9 s. The heap then stays at its peak, which a chunk bounds (memory stays
flat in the number of routes).
"""

from __future__ import annotations

import os
import sys

#: mallopt parameters (glibc's malloc.h): M_TRIM_THRESHOLD, M_MMAP_THRESHOLD.
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
#: Blocks up to this size come from the heap (glibc's largest mmap threshold on 64-bit
#: systems: 4 MiB x sizeof(long)); larger ones, rare, are still mapped and unmapped.
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
#: The heap's free top is handed back to the kernel only above this.
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024
#: The environment variables by which a user tunes glibc's malloc: a user who sets one keeps
#: their settings.
MALLOC_SETTINGS = (
    "MALLOC_MMAP_THRESHOLD_",
    "MALLOC_TRIM_THRESHOLD_",
    "MALLOC_TOP_PAD_",
    "MALLOC_MMAP_MAX_",
    "GLIBC_TUNABLES",
)

_done = False


def keep_freed_memory() -> bool:
    """Set this process's malloc thresholds (once; a forked worker inherits them); False where
    nothing was set: not glibc, or the user's environment tunes malloc itself."""
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux") or any(os.environ.get(k) for k in MALLOC_SETTINGS):
        return False
    import ctypes

    try:
        libc = ctypes.CDLL(None)
        if not hasattr(libc, "gnu_get_libc_version"):  # (musl: its mallopt does nothing)
            return False
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    # (the mmap threshold first: setting either turns glibc's own adjustment of both off)
    _done = bool(mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)) and bool(
        mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES)
    )
    return _done
