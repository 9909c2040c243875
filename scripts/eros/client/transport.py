"""The two ways to reach `eros serve`: its stdin/stdout (Pipe) or a TCP socket (Socket), and
one client stream over either (Connection: JSON lines out and in, skipping the answers to
requests given up on). The protocol is docs/server.md."""
import json
import socket

from eros.client.errors import ServerError


class Pipe:
    def __init__(self, process):
        self.process = process

    def send(self, line):
        self.process.stdin.write(line)
        self.process.stdin.flush()

    def receive(self):
        return self.process.stdout.readline()

    def close(self):
        try:
            self.process.stdin.close()
        except OSError:
            pass


class Socket:
    def __init__(self, host, port):
        self.socket = socket.create_connection((host, port))
        self.stream = self.socket.makefile("rb")

    def send(self, line):
        self.socket.sendall(line)

    def receive(self):
        return self.stream.readline()

    def close(self):
        self.stream.close()
        self.socket.close()


class Connection:
    """One client stream: its batches run one after another in the server."""

    def __init__(self, transport):
        self.transport = transport
        self.abandoned = set()  # ids of requests whose answers nobody waits for any more

    def send(self, request):
        self.transport.send((json.dumps(request) + "\n").encode())

    def receive(self):
        """The next response that is not for an abandoned request; None at the end of the stream."""
        while True:
            line = self.transport.receive()
            if not line:
                return None
            if not line.strip():
                continue
            try:
                response = json.loads(line)
            except json.JSONDecodeError:
                raise ServerError(f"eros serve wrote a line that is not JSON: {line[:200]!r}") from None
            rid = response.get("id") if isinstance(response, dict) else None
            if rid in self.abandoned:
                if response.get("type") in ("batch_done", "error"):
                    self.abandoned.discard(rid)
                continue
            return response
