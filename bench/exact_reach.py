#!/usr/bin/python3
"""How far the exact planner reaches (issue 18): whole runs of bench/exact_reach.yaml.

For each size n/m (agents/edges) it takes the first --seeds erdos-renyi graphs (connect: resample,
p = m / C(n, 2)) that have exactly m edges, runs each with `jamsim run --no-trace` under
`/usr/bin/time -v` and `timeout`, niced, one at a time, and prints one markdown row per run: the
graph's seed, wall and CPU time, peak RSS, how the run ended (finished, refused by which planner
limit with its message, or cut by the time cap) and the load average before it. A measurement, not a
test: nothing here is checked against a figure.

    bench/exact_reach.py                                  # the ladder of docs/planner.md
    bench/exact_reach.py --sizes 20/35 --seeds 1 --timeout 600 --set planner.node_limit=2000000000
    bench/exact_reach.py --sizes 15/25 --seeds 1 --trace /tmp/t.jsonl   # and its nodes per decision
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
LADDER = "6/8,8/12,10/15,12/20,15/25,18/30,19/32,20/32,20/33,20/34,20/35"


def validate(jamsim, scenario, sets):
    """The generated graph's m and kept seed, from `jamsim validate`; None for a graph it refuses
    (a draw past the planners' 64 edges, say), which has not the wanted m anyway."""
    r = subprocess.run([jamsim, "validate", scenario] + sets, capture_output=True, text=True)
    if r.returncode != 0:
        return None, None
    out = r.stdout
    m = int(re.search(r"generated: \S+ n = \d+, m = (\d+)", out).group(1))
    kept = int(re.search(r"\n\s+seed (\d+) after", out).group(1))
    return m, kept


def graph_sets(n, p, seed):
    return ["--set", f"network.generate.agents={n}", "--set", f"network.generate.p={p:.6g}",
            "--set", f"network.generate.seed={seed}"]


def seeds_for(jamsim, scenario, n, m, count, first=1, tries=2000):
    """The first `count` distinct kept seeds whose graph has exactly m edges."""
    p = m / (n * (n - 1) / 2)
    found = []
    for s in range(first, first + tries):
        got, kept = validate(jamsim, scenario, graph_sets(n, p, s))
        if got == m and kept not in found:
            found.append(kept)
            if len(found) == count:
                break
    return p, found


def time_field(text, name):
    m = re.search(r"^\s*" + re.escape(name) + r": (.*)$", text, re.M)
    return m.group(1).strip() if m else None


def wall_seconds(s):
    parts = [float(x) for x in s.split(":")]
    return sum(v * 60 ** i for i, v in enumerate(reversed(parts)))


def outcome(rc, err):
    """How a run ended, from its exit status and its stderr (GNU time's report removed)."""
    if rc == 124:
        return "time cap"
    if rc == 0:
        return "finished"
    for line in err.splitlines():
        at = line.find("planner.node_limit:")
        at = at if at >= 0 else line.find("planner.memory_limit:")
        if at >= 0:
            return "refused: " + line[at:].strip()
    lines = [ln for ln in err.splitlines() if ln.strip()]
    return f"exit {rc}: " + (lines[-1].strip() if lines else "")


def run_one(args, n, m, p, seed):
    load = os.getloadavg()[0]
    trace = ["--trace", args.trace] if args.trace else ["--no-trace"]
    sets = graph_sets(n, p, seed) + sum((["--set", s] for s in args.set), [])
    cmd = ["/usr/bin/time", "-v", "timeout", str(args.timeout), "nice", "-n", "10", args.jamsim,
           "run", args.scenario, "-q"] + trace + sets
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    err = r.stderr
    cut = err.find("\tCommand being timed:")
    own, report = (err[:cut], err[cut:]) if cut >= 0 else (err, "")
    rc = int(time_field(report, "Exit status") or r.returncode)
    rss = int(time_field(report, "Maximum resident set size (kbytes)") or 0)
    cpu = float(time_field(report, "User time (seconds)") or 0) + \
        float(time_field(report, "System time (seconds)") or 0)
    el = time_field(report, "Elapsed (wall clock) time (h:mm:ss or m:ss)")
    return {"n": n, "m": m, "seed": seed, "wall_s": wall_seconds(el) if el else wall,
            "cpu_s": cpu, "rss_mb": rss / 1024, "outcome": outcome(rc, own), "load": load,
            "cmd": " ".join(cmd[5:])}


def nodes_per_decision(path):
    """Per player: the decisions' `nodes` (count, median, max, total)."""
    per = {}
    with open(path) as f:
        for line in f:
            rec = json.loads(line)
            if rec.get("type") == "decision" and "nodes" in rec:
                per.setdefault(rec["player"], []).append(rec["nodes"])
    return {k: (len(v), statistics.median(v), max(v), sum(v)) for k, v in per.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jamsim", default=os.path.join(TOP, "build-rel", "jamsim"))
    ap.add_argument("--scenario", default=os.path.join(HERE, "exact_reach.yaml"))
    ap.add_argument("--sizes", default=LADDER, help="agents/edges, comma-separated")
    ap.add_argument("--seeds", type=int, default=3, help="graphs per size")
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--timeout", type=int, default=300, help="seconds per run")
    ap.add_argument("--set", action="append", default=[], help="extra KEY=VALUE for every run")
    ap.add_argument("--trace", help="write this trace (one run: --seeds 1) and sum its nodes")
    ap.add_argument("--json", help="append one JSON line per run to this file")
    args = ap.parse_args()

    print("| agents | edges | p | seed | wall s | CPU s | peak RSS MB | outcome | load (1 min) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for size in args.sizes.split(","):
        n, m = (int(x) for x in size.split("/"))
        p, seeds = seeds_for(args.jamsim, args.scenario, n, m, args.seeds, args.first_seed)
        for seed in seeds:
            r = run_one(args, n, m, p, seed)
            print(f"| {n} | {m} | {p:.4g} | {seed} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | "
                  f"{r['rss_mb']:.0f} | {r['outcome']} | {r['load']:.2f} |", flush=True)
            if args.json:
                with open(args.json, "a") as f:
                    f.write(json.dumps(r) + "\n")
            if args.trace and os.path.exists(args.trace):
                for player, (c, med, mx, tot) in sorted(nodes_per_decision(args.trace).items()):
                    print(f"  {player}: {c} decisions, nodes median {med:g}, max {mx}, "
                          f"total {tot}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
