"""The former home of what the scripts share, kept so that programs written against it go on
working: it re-exports the eros package's client and readers. New code imports eros.client,
eros.io and eros.plots.mpl (docs/python.md).

    sys.path.insert(0, "<repo>/scripts")
    import eroslib
    with eroslib.Server(eroslib.default_eros(), threads=2) as server:
        results = server.evaluate(genomes, {"seconds": 3})
"""
from eros.checkout import REPO
from eros.client import (MAX_BATCH, PROTOCOL_FIELDS, EvalError, RequestError, Server, ServerError,
                         add_eros_argument, default_eros, eval_command, require_eros, run_eval, six_decimals)
from eros.client.binary import BUILD_EROS
from eros.io import TraceError, fig8_parts, fitness_weights, parse_trace, read_json_lines, read_trace, run_genes
from eros.plots.mpl import pyplot

__all__ = ["REPO", "BUILD_EROS", "MAX_BATCH", "PROTOCOL_FIELDS", "EvalError", "RequestError", "Server", "ServerError",
           "add_eros_argument", "default_eros", "eval_command", "require_eros", "run_eval", "six_decimals",
           "TraceError", "fig8_parts", "fitness_weights", "parse_trace", "read_json_lines", "read_trace", "run_genes",
           "pyplot"]
