#!/usr/bin/env python3
"""Kernel scale (docs/performance.md, "Kernel scale"): scripted players on generated geometric
swarms of n = 250, 500 and 1000 agents (about 5 n edges), 1,000 steps each, timed as
`jamsim run` with the trace written to a file; prints wall time, peak RSS, trace bytes and bytes
per step record, so that linearity in n + m shows. Not a test.

Usage:
  bench/kernel_scale.py JAMSIM [--rounds R] [--sizes 250,500,1000] [--steps S] [--keep DIR]
  bench/kernel_scale.py --write N FILE [--steps S]   (one scenario; N = 1000 is
                                                    scenarios/swarm-1000-scripted.yaml)

The scripts are drawn from SplitMix64 (agents/random.hpp's generator) with a fixed seed, so a
scenario file is the same on every machine. The edge count m, which the scripts need, comes from
`jamsim validate` of the network alone.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

# Radius per n for about 5 n edges (average degree 10) in the unit square; seeds are the first
# to give a connected graph within a few resample tries.
RADIUS = {250: 0.118, 500: 0.0826, 1000: 0.058}
MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def below(self, n):
        return self.next() % n


def network(n):
    return (f"network:\n"
            f"  generate: {{kind: geometric, agents: {n}, radius: {RADIUS[n]}, seed: 1, "
            f"connect: resample}}\n"
            f"  weights: metropolis\n"
            f"  x0: {{uniform: [0, 10], seed: 3}}\n")


def edge_count(jamsim, n):
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(f"name: probe\nsteps: 1\n{network(n)}"
                "attacker: {strategy: none}\ndefender: {strategy: none}\n")
    try:
        out = subprocess.run([jamsim, "validate", f.name], check=True, capture_output=True,
                             text=True).stdout
    finally:
        os.unlink(f.name)
    return int(re.search(r"(\d+) edges", out).group(1))


def scripts(m, steps):
    """Each step the attacker jams 5 edges normally and 1 strongly, drawn afresh (so every step
    brings jam records), and the defender recovers 2 of the 5 normally jammed ones: each pays
    exactly its supply's growth, so both stay affordable."""
    rng = SplitMix64(2026)
    attack, defence = [], []
    for k in range(steps):
        picked = []
        while len(picked) < 6:
            e = rng.below(m)
            if e not in picked:
                picked.append(e)
        normal, strong = sorted(picked[:5]), [picked[5]]
        attack.append(f"    - {{k: {k}, normal: {normal}, strong: {strong}}}\n")
        defence.append(f"    - {{k: {k}, recover: {sorted(picked[:2])}}}\n")
    return "".join(attack), "".join(defence)


def scenario(jamsim, n, steps):
    m = edge_count(jamsim, n)
    attack, defence = scripts(m, steps)
    return (f"# Kernel scale (docs/performance.md): {n} agents on a generated geometric graph ({m}\n"
            f"# edges), both players scripted, so a run measures the kernel, the swarm, the link\n"
            f"# layer and the trace, not a planner. Each step the attacker jams 5 edges normally\n"
            f"# and 1 strongly, and the defender recovers 2 of the normal ones. Written by\n"
            f"# bench/kernel_scale.py --write {n} FILE --steps {steps}; do not edit by hand.\n"
            f"name: swarm-{n}-scripted\n"
            f"description: \"Generated geometric swarm, {n} agents, scripted jams and recoveries\"\n"
            f"steps: {steps}\n"
            f"{network(n)}"
            f"attacker:\n  strategy: scripted\n  energy: {{kappa: 7, rho: 7}}\n"
            f"  cost: {{normal: 1, strong: 2}}\n  script:\n{attack}"
            f"defender:\n  strategy: scripted\n  energy: {{kappa: 2, rho: 2}}\n"
            f"  cost: {{recover: 1}}\n  script:\n{defence}")


def timed_run(jamsim, path, trace):
    """Wall seconds and peak RSS (MiB) of one `jamsim run`, from the child's own rusage."""
    start = time.perf_counter()
    pid = os.spawnv(os.P_NOWAIT, jamsim, [jamsim, "run", "-q", path, "--trace", trace])
    _, status, usage = os.wait4(pid, 0)
    seconds = time.perf_counter() - start
    if status != 0:
        sys.exit(f"jamsim run {path} failed with status {status}")
    return seconds, usage.ru_maxrss / 1024.0


def bench(args):
    work = args.keep or tempfile.mkdtemp(prefix="kernel_scale.")
    os.makedirs(work, exist_ok=True)
    print(f"{'n':>6} {'m':>6} {'steps':>6} {'median s':>9} {'min s':>7} {'peak MiB':>9} "
          f"{'trace MiB':>10} {'B/step rec':>11}")
    for n in (int(s) for s in args.sizes.split(",")):
        path = os.path.join(work, f"swarm-{n}.yaml")
        with open(path, "w") as f:
            f.write(scenario(args.jamsim, n, args.steps))
        trace = os.path.join(work, f"swarm-{n}.trace.jsonl")
        runs = [timed_run(args.jamsim, path, trace) for _ in range(args.rounds)]
        times = sorted(t for t, _ in runs)
        steps = [len(line) + 1 for line in open(trace, "rb") if line.startswith(b'{"type":"step"')]
        m = edge_count(args.jamsim, n)
        print(f"{n:>6} {m:>6} {args.steps:>6} {times[len(times) // 2]:>9.3f} {times[0]:>7.3f} "
              f"{max(r for _, r in runs):>9.1f} {os.path.getsize(trace) / 2**20:>10.2f} "
              f"{sum(steps) / max(len(steps), 1):>11.0f}")
        if not args.keep:
            os.unlink(trace)
            os.unlink(path)
    if not args.keep:
        os.rmdir(work)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("jamsim", nargs="?", default="build/jamsim")
    p.add_argument("--write", nargs=2, metavar=("N", "FILE"))
    p.add_argument("--steps", type=int, default=1000)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--sizes", default="250,500,1000")
    p.add_argument("--keep", help="keep the scenarios and traces in this directory")
    args = p.parse_args()
    if args.write:
        n, path = int(args.write[0]), args.write[1]
        with open(path, "w") as f:
            f.write(scenario(args.jamsim, n, args.steps))
        return
    bench(args)


if __name__ == "__main__":
    main()
