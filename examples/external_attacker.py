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

import sys

from jamsim_peer import arguments, join, serve

TOLERANCE = 1e-9  # jamsim's energy tolerance (MODEL.md section 3)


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
    ap = arguments(__doc__.splitlines()[0], "unix:/tmp/jamsim-attacker.sock")
    ap.add_argument("--max-edges", type=int, default=1, help="edges (nodes) jammed per step at most")
    args = ap.parse_args()
    stream, welcome = join(args, "attacker", "greedy-python")
    if welcome is None:
        return 1
    return serve(stream, "decide", lambda decide: choose(decide, welcome, args.max_edges))


if __name__ == "__main__":
    sys.exit(main())
