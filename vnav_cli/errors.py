"""The vnav error hierarchy: the core raises these, the CLI turns them into one-line messages."""


def one_line(message: str) -> str:
    """The message with newlines and other unprintable characters escaped, as one line."""
    if message.isprintable():
        return message
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)


#: Byte-order marks of the encodings a text file that is not UTF-8 is most often saved in
#: (Windows' "Unicode" is UTF-16): (mark, name), the longer first.
_BOMS = (
    (b"\xff\xfe\x00\x00", "UTF-32"), (b"\x00\x00\xfe\xff", "UTF-32"),
    (b"\xff\xfe", "UTF-16"), (b"\xfe\xff", "UTF-16"),
)  # fmt: skip


#: Without a byte-order mark: (encoding, bytes a character, the one of them that is not NUL)
#: for text of Latin letters, whose every character then has NUL bytes beside it.
_NUL_LANES = (("UTF-32", 4, 0), ("UTF-32", 4, 3), ("UTF-16", 2, 0), ("UTF-16", 2, 1))


def encoding_hint(data: bytes) -> str:
    """For bytes that are not UTF-8 text (or hold NUL bytes): "; it is UTF-16 text (...): save
    it as UTF-8" when a byte-order mark says which encoding they are, or when their first
    characters have the NUL bytes beside them that UTF-16 or UTF-32 without a mark gives
    (a NUL byte is UTF-8, so such text decodes, and said 'character #x0000 is not allowed' or
    'binary data'); else ""."""
    for mark, name in _BOMS:
        if data.startswith(mark):
            return f"; it is {name} text (its byte-order mark says so): save it as UTF-8"
    for name, width, lane in _NUL_LANES:
        head = data[: min(len(data), 256) // width * width]
        if len(head) < 4 * width:
            continue
        chars = head[lane::width]
        if all(chars) and not any(b for i, b in enumerate(head) if i % width != lane):
            return (
                f"; it looks like {name} text without a byte-order mark (NUL bytes beside every "
                "character): save it as UTF-8"
            )
    return ""


#: Exit statuses, one scheme for every command (README, `vnav --help`).
EXIT_OK = 0
#: The work ran but something is wrong with its result: rows that failed in a batch, figures
#: that moved in a check, an output that could not be written.
EXIT_RESULT = 1
#: Bad usage or bad input: a missing file, an invalid plan, route file, baseline or PDB.
EXIT_INPUT = 2


class VnavError(Exception):
    """Base of every error vnav reports to a user (one line, no traceback); exit_code is its
    exit status: bad input unless a subclass says otherwise."""

    exit_code = EXIT_INPUT


class AtmosphereError(VnavError):
    """An atmosphere query outside the model's range (e.g. above 20 km)."""


class FlightPlanError(VnavError):
    """A flight plan that cannot be read or is not valid."""


class PdbError(VnavError):
    """A Performance Database that cannot be found, read or is not valid."""


class PdbRangeError(PdbError):
    """A lookup outside a PDB table's grid."""


class RouteError(VnavError):
    """An unknown airport or a route that cannot be built."""


class ModelError(VnavError):
    """The aircraft model (OpenAP) is missing or cannot model the aircraft."""
