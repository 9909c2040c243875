"""Reading an `eros eval --trace` file: its header, its ticks and its closing result, with
TraceError naming the file when it is not a trace (a trace cut short by a kill is read up
to its last whole line)."""
import io
import sys

from eros.io.jsonlines import parse_json_lines


class TraceError(ValueError):
    """A file that is not a readable eros trace; the message names it and says why."""


def parse_trace(path):
    """An `eros eval --trace` file as (header, ticks, result): result is the closing
    trace_result line, None in a trace cut short (a full disk, a kill), whose half-written
    last line is left out. TraceError if it is not a trace."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise TraceError(f"cannot read {path}: {e.strerror}") from None
    return parse_trace_bytes(data, path)


def parse_trace_bytes(data, path):
    """parse_trace of a trace's bytes (the file PATH's, named in the messages)."""
    try:
        lines = io.StringIO(data.decode("utf-8"), newline=None).readlines()  # as a text-mode file reads
    except UnicodeDecodeError:
        raise TraceError(f"{path}: not an eros trace (not text)") from None
    try:
        lines = parse_json_lines(lines, path, growing=True)
    except ValueError as e:  # a line before the last that is not JSON: the message names it
        raise TraceError(str(e)) from None
    except RecursionError:
        raise TraceError(f"{path}: not an eros trace (JSON nested too deeply)") from None
    if not lines or not all(isinstance(line, dict) for line in lines) or lines[0].get("event") != "trace_header":
        raise TraceError(f"{path}: not an eros trace (no trace_header line)")
    result = lines[-1] if len(lines) > 1 and lines[-1].get("event") == "trace_result" else None
    ticks = lines[1:-1] if result is not None else lines[1:]
    if not ticks:
        raise TraceError(f"{path}: the trace has no ticks")
    return lines[0], ticks, result


def read_trace(path):
    """parse_trace for a script's main: exits with the message if it is not a trace."""
    try:
        return parse_trace(path)
    except TraceError as e:
        sys.exit(str(e))
