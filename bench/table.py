#!/usr/bin/env python3
"""Prints the benchmark table of bench/run.sh (Markdown) from Google Benchmark JSON files, and
times the whole `jamsim run scenarios/paper-case-1.yaml --steps 1000` process (trace written)."""
import argparse
import collections
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def medians(path):
    """name -> (seconds, counters) from the median aggregates (or single runs)."""
    data = json.load(open(path))
    out = collections.OrderedDict()
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"]).replace("/real_time", "")
        out[name] = (b["real_time"] * UNIT[b["time_unit"]], b)
    return data.get("context", {}), out


def fmt_time(s):
    if s is None:
        return "-"
    if s < 1e-3:
        return f"{s * 1e6:.1f} µs"
    if s < 1:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.2f} s"


def fmt_count(v):
    if v is None:
        return "-"
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if v >= scale:
            return f"{v / scale:.3g}{unit}"
    return f"{v:.0f}"


def machine(context):
    cpu = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = context.get("load_avg", [])
    return (f"{cpu}, {context.get('num_cpus', os.cpu_count())} cores at "
            f"{context.get('mhz_per_cpu', '?')} MHz, {platform.system()} {platform.release()}; "
            f"load average at start {', '.join(f'{x:.2f}' for x in load)}; {context.get('date', '')}")


def whole_process(jamsim, root, runs=11):
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "c1.jsonl")
        for _ in range(runs):
            start = time.perf_counter()
            subprocess.run([jamsim, "run", "scenarios/paper-case-1.yaml", "--steps", "1000", "--trace", trace,
                            "-q"], cwd=root, check=True)
            times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--decisions", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--jamsim")
    ap.add_argument("--root", default=".")
    args = ap.parse_args()

    context, decisions = medians(args.decisions)
    commit = subprocess.run(["git", "-C", args.root, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    # Say so only when the binaries were built from something other than the commit.
    dirty = subprocess.run(["git", "-C", args.root, "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    print(f"Machine: {machine(context)}; commit {commit or '?'}"
          f"{' (plus uncommitted changes)' if dirty else ''}.\n")
    _, runs = medians(args.runs)
    one, two = (runs.pop(f"capacity/threads={t}", None) for t in (1, 2))
    if one and two:
        print(f"Parallel capacity: a fixed busy loop ran {one[0] / two[0]:.2f}× as fast on 2 threads as on 1 "
              "(2.00× when the second core is all there). The `2 copies` column is the same measure for each "
              "decision itself: two single-thread copies of it at once, 2 × planner / their time; read the "
              "1→2 threads column against it.\n")

    cases = {}
    for name, (secs, b) in decisions.items():
        case, kind = name.replace("decision/", "").rsplit("/", 1)
        cases.setdefault(case, {})[kind] = (secs, b)
    families = ["paper", "path", "cycle", "star", "complete", "random"]

    def order(case):
        parts = case.split("/")
        fields = dict(p.split("=") for p in parts[1:-1])
        return (families.index(parts[0]) if parts[0] in families else 99, int(fields.get("m", 0)),
                int(fields.get("h", 0)), -int(fields.get("hq", fields.get("h", 0))), int(fields.get("B", 0)),
                parts[-1])

    cases = collections.OrderedDict((k, cases[k]) for k in sorted(cases, key=order))
    print("Decisions (one exact decision; time per decision, median of 3):\n")
    print("| case | planner | nodes | nodes/s | baseline | baseline nodes | baseline/planner | 1→2 threads "
          "| 2 copies |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for case, kinds in cases.items():
        p = kinds.get("planner")
        bl = kinds.get("baseline")
        t2 = kinds.get("planner_t2")
        x2 = kinds.get("planner_x2")
        if p is None:
            continue
        nodes = p[1].get("nodes")
        rate = nodes / p[0] if nodes else None
        ratio = f"{bl[0] / p[0]:.0f}×" if bl else "-"
        speed = f"{p[0] / t2[0]:.2f}×" if t2 else "-"
        # Two single-thread copies at once: the most a second core gives this work, right now.
        copies = f"{2 * p[0] / x2[0]:.2f}×" if x2 else "-"
        print(f"| {case} | {fmt_time(p[0])} | {fmt_count(nodes)} | {fmt_count(rate)} | "
              f"{fmt_time(bl[0]) if bl else '-'} | {fmt_count(bl[1].get('nodes')) if bl else '-'} | {ratio} | {speed} | {copies} |")

    runs = collections.OrderedDict(sorted(runs.items()))
    print("\nWhole runs (trace serialised, not written to disk; median of 3):\n")
    print("| run | time | steps/s |")
    print("|---|---:|---:|")
    for name, (secs, b) in runs.items():
        print(f"| {name.replace('run/', '')} | {fmt_time(secs)} | {fmt_count(b.get('steps_per_s'))} |")

    if args.jamsim:
        med, lo, hi = whole_process(args.jamsim, args.root)
        print(f"\nWhole process `jamsim run scenarios/paper-case-1.yaml --steps 1000` (trace written): "
              f"median {fmt_time(med)} of 11 (min {fmt_time(lo)}, max {fmt_time(hi)}).")


if __name__ == "__main__":
    main()
