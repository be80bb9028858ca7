#!/usr/bin/python3
"""A swarm for jamsim in plain Python (standard library only): where a drone simulator plugs in.

    python3 examples/external_swarm.py [ENDPOINT]     # default unix:/tmp/jamsim-swarm.sock
    build/jamsim run examples/external-swarm.yaml

jamsim decides which radio links are up at each step (the players jam and recover them); this
process owns the agents. At each `step` it gets the active edges E_k and answers with the agents'
next states X[k+1] (docs/protocol.md). Here the update is MODEL.md's consensus,
x_i += sum over active edges (i,j) of a_e (x_j - x_i), so the run matches jamsim's own swarm; a drone
simulator would instead feed the links to its flight controllers and report their positions.
A scenario that gives this peer a `token` (docs/protocol.md, "Tokens") needs it in the hello:
pass it with --token or in the JAMSIM_TOKEN environment variable (which keeps it out of `ps`).
"""

import argparse
import json
import os
import socket
import sys
import time

PROTOCOL = 2


def connect(endpoint, patience):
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
            time.sleep(0.05)


class Stream:
    """JSON Lines over a socket."""

    def __init__(self, sock):
        self.sock = sock
        self.buf = b""

    def read(self):
        while b"\n" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                return None
            self.buf += chunk
        line, self.buf = self.buf.split(b"\n", 1)
        return json.loads(line)

    def send(self, message):
        self.sock.sendall((json.dumps(message) + "\n").encode())


class Swarm:
    def __init__(self, welcome):
        self.edges = welcome["edges"]
        self.weights = welcome["weights"]
        self.dim = welcome["dim"]
        self.x = [[v] if self.dim == 1 else list(v) for v in welcome["x0"]]

    def step(self, active):
        current = self.x
        nxt = [list(row) for row in current]
        # Edge by edge, in ascending order, as jamsim's consensus does: the same floating-point
        # operations in the same order give the same numbers.
        for e in sorted(active):
            u, v = self.edges[e]
            a = self.weights[e]
            for c in range(self.dim):
                diff = current[v][c] - current[u][c]
                nxt[u][c] += a * diff
                nxt[v][c] -= a * diff
        self.x = nxt
        return [row[0] for row in nxt] if self.dim == 1 else nxt


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("endpoint", nargs="?", default="unix:/tmp/jamsim-swarm.sock")
    ap.add_argument("--patience", type=float, default=30, help="seconds to keep trying to connect")
    ap.add_argument("--token", default=os.environ.get("JAMSIM_TOKEN"),
                    help="the scenario's token for this peer (default: $JAMSIM_TOKEN; none if unset)")
    args = ap.parse_args()

    stream = Stream(connect(args.endpoint, args.patience))
    hello = {"type": "hello", "protocol": PROTOCOL, "role": "swarm", "name": "consensus-python"}
    if args.token:
        hello["token"] = args.token
    stream.send(hello)
    welcome = stream.read()
    if welcome is None or welcome["type"] != "welcome":
        print("jamsim refused the hello:", welcome, file=sys.stderr)
        return 1
    swarm = Swarm(welcome)
    while True:
        message = stream.read()
        if message is None:
            print("jamsim closed the connection", file=sys.stderr)
            return 1
        if message["type"] == "step":
            stream.send({"type": "state", "k": message["k"], "x": swarm.step(message["active"])})
        elif message["type"] == "bye":
            return 0
        elif message["type"] == "error":
            print("jamsim:", message["message"], file=sys.stderr)
            if message.get("fatal", True):
                return 1


if __name__ == "__main__":
    sys.exit(main())
