"""What the server client raises: ServerError when `eros serve` fails, RequestError when it
refuses one request (docs/server.md's error codes)."""


class ServerError(RuntimeError):
    """`eros serve` failed: it exited, closed its output, or answered what was not asked."""


class RequestError(ServerError):
    """The server refused a request with an `error` response (code, message: docs/server.md)."""

    def __init__(self, code, message, request_id=None):
        self.code, self.message, self.request_id = code, message, request_id
        hint = ""
        if code == "unknown_field" and "'settings.episode'" in str(message):
            hint = " (this eros is older than per-request episode settings: rebuild it)"
        super().__init__(f"eros serve refused request {request_id}: {code}: {message}{hint}")
