#!/usr/bin/python3
"""A co-simulation peer for tests/app/cosim/test_cosim.cpp: plays a role well or misbehaves on purpose.

    peer.py ENDPOINT ROLE BEHAVIOUR [--script JSON] [--count N] [--delay S] [--protocol V]

ENDPOINT is tcp://HOST:PORT or unix:PATH (jamsim listens there; this peer retries connecting).
ROLE is attacker, defender or swarm. The first --count requests (default 0) get proper answers,
then the BEHAVIOUR starts:

  script        play --script, a JSON object {"k": action}, for the committed steps (swarm:
                run jamsim's consensus update, with the weights from the welcome)
  malformed     answer with a line that is not JSON
  unaffordable  answer with a plan that acts on everything at every committed step
  silent        join, then never answer
  die           exit without a word
  flood         answer with 2 MiB and no newline
  late          answer one request after --delay seconds, the rest at once
  error         answer with an error message
  bad-shape     swarm: answer with one row too few
  overflow      swarm: answer with a number that overflows a double (1e400)
  no-hello      connect and never say hello
  bad-hello     say a hello that is not JSON (cut short after the token)

--protocol sets the version in the hello (default 2); --token T (default: the JAMSIM_TOKEN
environment variable) puts a token in it, --bad-token sends its reverse instead.
--welcome PATH writes the welcome to PATH as {"welcome": ..., "derived": ...}, "derived" being the
link table this peer computes itself from the welcome's sinr parameters (MODEL.md section 2), so a
test can check that the welcome tells a peer everything the in-process planner knows, and for a
unix: endpoint "socket_mode", the permission bits of the socket file. --ready PATH creates PATH once connected;
--after PATH waits (up to 10 s) for PATH to exist before connecting, so that a test can order two
peers' connections without guessing at start-up times. Exits 0 after jamsim's bye, 3 after its
error, 4 when jamsim closes the stream without either.
"""

import argparse
import json
import os
import sys
import time

# The protocol's client code is the examples' (examples/jamsim_peer.py), so the tests exercise it.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples"))
from jamsim_peer import Stream, connect, consensus  # noqa: E402


def derived_link_table(welcome):
    """[up without boost, up with boost] per jamming level and edge, from the model's parameters."""
    m = len(welcome["edges"])
    if welcome["link"] == "binary":
        return [{"none": [True, True], "normal": [False, True], "strong": [False, False]}] * m
    p = welcome["sinr"]
    jam = {"none": 0.0, "normal": p["jam_normal"], "strong": p["jam_strong"]}
    table = []
    for e in range(m):
        row = {}
        for level, power in jam.items():
            row[level] = [p["gains"][e] * tx / (p["noise"] + p["jam_gains"][e] * power) >= p["threshold"]
                          for tx in (p["tx_power"], p["boost_power"])]
        table.append(row)
    return table


def answer(msg, welcome, script):
    if msg["type"] == "decide":
        lo, hi = msg["commit"]
        return {"type": "plan", "k": msg["k"], "actions": [script.get(str(t), {}) for t in range(lo, hi + 1)]}
    return {"type": "state", "k": msg["k"], "x": consensus(welcome, msg["active"], msg["x"])}


def everything(msg, welcome):
    lo, hi = msg["commit"]
    m = len(welcome["edges"])
    if msg["role"] == "attacker":
        key = "strong_nodes" if msg["mode"] == "node" else "strong"
        count = welcome["agents"] if msg["mode"] == "node" else m
        act = {key: list(range(count))}
    else:
        act = {"recover": list(range(m))}
    return {"type": "plan", "k": msg["k"], "actions": [act for _ in range(lo, hi + 1)]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("endpoint")
    ap.add_argument("role")
    ap.add_argument("behaviour")
    ap.add_argument("--script", default="{}")
    ap.add_argument("--count", type=int, default=0)
    ap.add_argument("--delay", type=float, default=1.0)
    ap.add_argument("--protocol", type=int, default=2)
    ap.add_argument("--token", default=os.environ.get("JAMSIM_TOKEN"))
    ap.add_argument("--bad-token", action="store_true")
    ap.add_argument("--welcome")
    ap.add_argument("--ready")
    ap.add_argument("--after")
    args = ap.parse_args()
    script = json.loads(args.script)

    if args.after:
        until = time.monotonic() + 10.0
        while not os.path.exists(args.after) and time.monotonic() < until:
            time.sleep(0.01)
    sock = connect(args.endpoint)
    if args.ready:
        open(args.ready, "w").close()
    io = Stream(sock)
    if args.behaviour == "no-hello":
        # Holds a connection open without a word until jamsim closes it.
        while sock.recv(65536):
            pass
        return 4
    if args.behaviour == "bad-hello":
        sock.sendall(('{"type": "hello", "protocol": %d, "role": "%s", "token": "%s\n'
                      % (args.protocol, args.role, args.token or "")).encode())
        reply = io.read()
        return 3 if reply is not None and reply.get("type") == "error" else 4
    hello = {"type": "hello", "protocol": args.protocol, "role": args.role, "name": "test-" + args.behaviour}
    if args.token:
        hello["token"] = args.token[::-1] if args.bad_token else args.token
    io.send(hello)
    welcome = io.read()
    if welcome is None:
        return 4
    if welcome["type"] == "error":
        return 3
    if args.welcome:
        with open(args.welcome + ".part", "w") as out:
            dump = {"welcome": welcome, "derived": derived_link_table(welcome)}
            if args.endpoint.startswith("unix:"):
                dump["socket_mode"] = os.stat(args.endpoint[len("unix:"):]).st_mode & 0o7777
            json.dump(dump, out)
        os.replace(args.welcome + ".part", args.welcome)
    answered = 0
    while True:
        msg = io.read()
        if msg is None:
            return 4
        if msg["type"] == "bye":
            return 0
        if msg["type"] == "error":
            if msg.get("fatal", True):
                return 3
            continue
        b = args.behaviour
        answered += 1
        # The first --count requests get proper answers; the misbehaviour starts after them.
        if b == "script" or answered <= args.count:
            io.send(answer(msg, welcome, script))
        elif b == "malformed":
            sock.sendall(b"{this is not json\n")
        elif b == "unaffordable":
            io.send(everything(msg, welcome))
        elif b == "silent":
            continue
        elif b == "die":
            sock.close()
            return 0
        elif b == "flood":
            try:
                sock.sendall(b"x" * (2 << 20))
            except OSError:
                return 4
        elif b == "late":
            if answered == args.count + 1:
                time.sleep(args.delay)
            io.send(answer(msg, welcome, script))
        elif b == "error":
            io.send({"type": "error", "message": "the policy crashed"})
        elif b == "bad-shape":
            reply = answer(msg, welcome, script)
            reply["x"] = reply["x"][:-1]
            io.send(reply)
        elif b == "overflow":
            rest = ", 0" * (welcome["agents"] - 1)
            sock.sendall(('{"type": "state", "k": %d, "x": [1e400%s]}\n' % (msg["k"], rest)).encode())
        else:
            raise SystemExit("unknown behaviour " + b)

if __name__ == "__main__":
    sys.exit(main())
