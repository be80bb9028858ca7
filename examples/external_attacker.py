#!/usr/bin/python3
"""An attacker for jamsim in plain Python (standard library only): a stand-in for a learned policy.

    python3 examples/external_attacker.py [ENDPOINT]     # default unix:/tmp/jamsim-attacker.sock
    build/jamsim run examples/external-attacker.yaml

jamsim listens on the scenario's endpoint; this process connects (retrying for a while, so it may
start first), says hello, and then answers every `decide` with a `plan` (docs/protocol.md). The
policy is a greedy one: at each committed step it jams, normally, the edges across which the agents
disagree most, as many as its energy allows (at most --max-edges). In node mode it attacks the
nodes with the largest total disagreement to their neighbours. Replace `choose` with your own.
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
TOLERANCE = 1e-9  # jamsim's energy tolerance (MODEL.md section 3)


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


def gap(x, i, j):
    a = x[i] if isinstance(x[i], list) else [x[i]]
    b = x[j] if isinstance(x[j], list) else [x[j]]
    return sum((p - q) ** 2 for p, q in zip(a, b))


def choose(decide, welcome, max_edges):
    """The plan for the committed steps: one action per step, affordable step by step."""
    me = decide["players"]["attacker"]
    edges = welcome["edges"]
    x = decide["x"]
    node_mode = decide["mode"] == "node"
    if node_mode:
        score = [0.0] * welcome["agents"]
        for u, v in edges:
            score[u] += gap(x, u, v)
            score[v] += gap(x, u, v)
        ranked = sorted(range(welcome["agents"]), key=lambda i: -score[i])
    else:
        # Only edges that normal jamming takes down are worth paying for (with link: sinr some are
        # not); the welcome's link_table says which (protocol 2; a binary model: all of them).
        table = welcome.get("link_table")
        useful = [e for e in range(len(edges)) if table is None or not table[e]["normal"][0]]
        ranked = sorted(useful, key=lambda e: -gap(x, *edges[e]))
    cost = me["cost"]["normal"]
    spent = me["spent"]
    first, last = decide["commit"]
    actions = []
    for t in range(first, last + 1):
        budget = me["kappa"] + me["rho"] * t - spent
        count = 0
        while count < min(max_edges, len(ranked)) and cost * (count + 1) <= budget + TOLERANCE:
            count += 1
        chosen = sorted(ranked[:count])
        spent += cost * count
        actions.append({"k": t, "normal_nodes" if node_mode else "normal": chosen})
    return {"type": "plan", "k": decide["k"], "actions": actions}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("endpoint", nargs="?", default="unix:/tmp/jamsim-attacker.sock")
    ap.add_argument("--max-edges", type=int, default=1, help="edges (nodes) jammed per step at most")
    ap.add_argument("--patience", type=float, default=30, help="seconds to keep trying to connect")
    ap.add_argument("--token", default=os.environ.get("JAMSIM_TOKEN"),
                    help="the scenario's token for this peer (default: $JAMSIM_TOKEN; none if unset)")
    args = ap.parse_args()

    stream = Stream(connect(args.endpoint, args.patience))
    hello = {"type": "hello", "protocol": PROTOCOL, "role": "attacker", "name": "greedy-python"}
    if args.token:
        hello["token"] = args.token
    stream.send(hello)
    welcome = stream.read()
    if welcome is None or welcome["type"] != "welcome":
        print("jamsim refused the hello:", welcome, file=sys.stderr)
        return 1
    while True:
        message = stream.read()
        if message is None:
            print("jamsim closed the connection", file=sys.stderr)
            return 1
        if message["type"] == "decide":
            stream.send(choose(message, welcome, args.max_edges))
        elif message["type"] == "bye":
            return 0
        elif message["type"] == "error":
            print("jamsim:", message["message"], file=sys.stderr)
            if message.get("fatal", True):
                return 1


if __name__ == "__main__":
    sys.exit(main())
