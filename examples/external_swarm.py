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

import sys

from jamsim_peer import arguments, consensus, join, serve


class Swarm:
    """The agents' states, kept here: jamsim sends only the active edges of each step."""

    def __init__(self, welcome):
        self.welcome = welcome
        self.x = welcome["x0"]

    def step(self, active):
        self.x = consensus(self.welcome, active, self.x)
        return self.x


def main():
    args = arguments(__doc__.splitlines()[0], "unix:/tmp/jamsim-swarm.sock").parse_args()
    stream, welcome = join(args, "swarm", "consensus-python")
    if welcome is None:
        return 1
    swarm = Swarm(welcome)
    return serve(stream, "step",
                 lambda step: {"type": "state", "k": step["k"], "x": swarm.step(step["active"])})


if __name__ == "__main__":
    sys.exit(main())
