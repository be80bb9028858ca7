"""The client side of jamsim's co-simulation protocol (docs/protocol.md), standard library only.

The example peers (external_attacker.py, external_swarm.py) and the tests' misbehaving peer
(tests/peers/peer.py) import it, so that connecting, the JSON Lines framing, the hello and
MODEL.md's consensus update are written once. Keep it beside the examples: a peer run as
`python3 examples/NAME.py` finds it there.
"""

import argparse
import json
import os
import socket
import sys
import time

PROTOCOL = 2


def connect(endpoint, patience=10.0):
    """A socket to jamsim's ENDPOINT (tcp://HOST:PORT or unix:PATH), retrying for PATIENCE seconds
    so that the peer may start before jamsim listens."""
    until = time.monotonic() + patience
    while True:
        sock = None
        try:
            if endpoint.startswith("unix:"):
                sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
                sock.connect(endpoint[len("unix:"):])
            elif endpoint.startswith("tcp://"):
                host, port = endpoint[len("tcp://"):].rsplit(":", 1)
                sock = socket.create_connection((host.strip("[]"), int(port)))
            else:
                raise SystemExit("endpoint must be tcp://HOST:PORT or unix:PATH, got " + endpoint)
            return sock
        except OSError:
            if sock is not None:
                sock.close()
            if time.monotonic() > until:
                raise
            time.sleep(0.02)


class Stream:
    """JSON Lines over a socket."""

    def __init__(self, sock):
        self.sock = sock
        self.buf = b""

    def read(self):
        """The next message, or None once jamsim has closed the stream."""
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                return None
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return json.loads(line)

    def send(self, message):
        self.sock.sendall((json.dumps(message) + "\n").encode())


def consensus(welcome, active, x):
    """X[k+1] from X[k] = x over the ACTIVE edges: x_i += sum over active (i,j) of a_e (x_j - x_i),
    edge by edge in ascending order as agents/consensus.cpp does, so the numbers agree to the
    last bit."""
    dim = welcome["dim"]
    rows = [[v] if dim == 1 else list(v) for v in x]
    nxt = [list(row) for row in rows]
    for e in sorted(active):
        u, v = welcome["edges"][e]
        a = welcome["weights"][e]
        for c in range(dim):
            diff = rows[v][c] - rows[u][c]
            nxt[u][c] += a * diff
            nxt[v][c] -= a * diff
    return [row[0] for row in nxt] if dim == 1 else nxt


def arguments(description, default_endpoint):
    """The command line every example peer takes: ENDPOINT, --patience and --token."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("endpoint", nargs="?", default=default_endpoint)
    ap.add_argument("--patience", type=float, default=30, help="seconds to keep trying to connect")
    ap.add_argument("--token", default=os.environ.get("JAMSIM_TOKEN"),
                    help="the scenario's token for this peer (default: $JAMSIM_TOKEN; none if unset)")
    return ap


def join(args, role, name):
    """Connects, says hello as ROLE, and returns (stream, welcome); welcome is None when jamsim
    refused the hello (the reason is printed)."""
    stream = Stream(connect(args.endpoint, args.patience))
    hello = {"type": "hello", "protocol": PROTOCOL, "role": role, "name": name}
    if args.token:
        hello["token"] = args.token
    stream.send(hello)
    welcome = stream.read()
    if welcome is None or welcome["type"] != "welcome":
        print("jamsim refused the hello:", welcome, file=sys.stderr)
        return stream, None
    return stream, welcome


def serve(stream, request, answer):
    """Answers every message of type REQUEST with answer(message) until jamsim's bye (returns 0),
    a fatal error or a closed stream (returns 1)."""
    while True:
        message = stream.read()
        if message is None:
            print("jamsim closed the connection", file=sys.stderr)
            return 1
        if message["type"] == request:
            stream.send(answer(message))
        elif message["type"] == "bye":
            return 0
        elif message["type"] == "error":
            print("jamsim:", message["message"], file=sys.stderr)
            if message.get("fatal", True):
                return 1
