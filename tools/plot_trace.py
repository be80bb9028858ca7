#!/usr/bin/python3
"""Figures of one jamsim run, from its trace (docs/trace.md), as PNG and SVG.

    /usr/bin/python3 tools/plot_trace.py TRACE --out DIR [--timeline-steps N] [--dpi D]

writes into DIR:

  states.png/.svg    agent states X[k+1] over time; steps whose active graph G^D_k was
                     disconnected are shaded (the paper's Fig. 3)
  energy.png/.svg    the defender's wasted energy and supplied energy kappa^D + rho^D k, and the
                     attacker's spent and supplied energy (the paper's Fig. 4)
  timeline.png/.svg  the decision timeline (the paper's Fig. 1): each player's decision steps,
                     horizon windows (open circles) and committed steps (filled), over a per-edge
                     raster of normal/strong jamming and effective/wasted recovery
  clusters.png/.svg  components of G^D_k, clusters (components of the union of the active graphs
                     over the trailing summary window) and state groups, over time

Needs matplotlib (Debian: python3-matplotlib). Exit status: 0 ok, 2 bad input (unreadable or
malformed trace), 1 anything else (matplotlib missing, a figure could not be written).
"""

import argparse
import json
import math
import os
import sys

FIGURES = ("states", "energy", "timeline", "clusters")

# One colour per player, and per raster state, used in every figure.
ATTACKER = "#c0392b"
DEFENDER = "#1e8449"
RASTER_STATES = [
    ("none", "#ffffff"),
    ("normal jam", "#f5b041"),
    ("strong jam", "#922b21"),
    ("effective recovery", "#27ae60"),
    ("wasted recovery (strong jam)", "#7d3c98"),
    ("wasted recovery (not jammed)", "#85c1e9"),
]


class TraceError(Exception):
    pass


def read_trace(path):
    try:
        handle = open(path, encoding="utf-8")
    except OSError as e:
        raise TraceError(f"{path}: cannot read file: {e.strerror}")
    trace = {"header": None, "steps": [], "decisions": [], "summary": None, "errors": []}
    with handle:
        for number, line in enumerate(handle, 1):
            if not line.strip():
                continue
            try:
                event = json.loads(line)
            except json.JSONDecodeError as e:
                raise TraceError(f"{path}:{number}: not a JSON object: {e}")
            if not isinstance(event, dict) or not isinstance(event.get("type"), str):
                raise TraceError(f'{path}:{number}: a trace event needs a string "type"')
            kind = event["type"]
            if kind == "header":
                trace["header"] = event
            elif kind == "step":
                for key in ("k", "normal", "strong", "recover", "active", "x", "components",
                            "spent_A", "spent_D", "supply_A", "supply_D", "wasted_D"):
                    if key not in event:
                        raise TraceError(f"{path}:{number}: step record without {key!r}")
                if event["k"] != len(trace["steps"]):
                    raise TraceError(f"{path}:{number}: step {event['k']} where step "
                                     f"{len(trace['steps'])} was expected")
                trace["steps"].append(event)
            elif kind == "decision":
                trace["decisions"].append(event)
            elif kind == "summary":
                trace["summary"] = event
            elif kind == "error":
                trace["errors"].append(event.get("message", ""))
    if trace["header"] is None:
        raise TraceError(f"{path}: no header record (is this a jamsim trace?)")
    if not trace["steps"]:
        raise TraceError(f"{path}: no step records")
    return trace


def components(n, edges, active):
    """Component label of each agent in (V, active), by union-find."""
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for e in active:
        a, b = find(edges[e][0]), find(edges[e][1])
        if a != b:
            parent[max(a, b)] = min(a, b)
    return [find(i) for i in range(n)]


def state_groups(x, tol):
    """Number of groups of agents whose states lie within tol (single linkage)."""
    n = len(x)
    rows = [v if isinstance(v, list) else [v] for v in x]
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if math.dist(rows[i], rows[j]) <= tol:
                a, b = find(i), find(j)
                parent[max(a, b)] = min(a, b)
    return len({find(i) for i in range(n)})


def window_of(trace):
    if trace["summary"] and trace["summary"].get("window"):
        return int(trace["summary"]["window"])
    # MODEL.md section 9: max(lcm(T^A, T^D), 10), period 1 for non-periodic players.
    periods = []
    for who in ("attacker", "defender"):
        schedule = trace["header"].get(who, {}).get("schedule", {})
        periods.append(int(schedule.get("period", 1)))
    return max(math.lcm(*periods), 10)


def title_of(trace, what):
    header = trace["header"]
    name = header.get("scenario", "?")
    suffix = "" if not trace["errors"] else " (run stopped on an error)"
    return f"{name}: {what}{suffix}"


def shade_disconnected(ax, steps):
    """Shade [k, k + 1] for every step k whose active graph was disconnected, in merged runs."""
    start = None
    for s in steps + [None]:
        broken = s is not None and s["components"] > 1
        if broken and start is None:
            start = s["k"]
        if not broken and start is not None:
            end = s["k"] if s is not None else steps[-1]["k"] + 1
            ax.axvspan(start, end, color="#d5d8dc", alpha=0.6, lw=0, zorder=0)
            start = None


def plot_states(plt, trace):
    steps = trace["steps"]
    first = steps[0]["x"][0]
    dims = len(first) if isinstance(first, list) else 1
    fig, axes = plt.subplots(dims, 1, figsize=(8, 3.2 * dims), squeeze=False, sharex=True)
    # Step records carry X[k+1]; the header's x0 adds X[0] (older traces lack it, and a trace
    # cut to later steps does not start there).
    states = [s["x"] for s in steps]
    times = [s["k"] + 1 for s in steps]
    x0 = trace["header"].get("x0")
    if x0 is not None and steps[0]["k"] == 0:
        states.insert(0, x0)
        times.insert(0, 0)
    n = len(steps[0]["x"])
    for d in range(dims):
        ax = axes[d][0]
        shade_disconnected(ax, steps)
        for i in range(n):
            values = [x[i][d] if dims > 1 else x[i] for x in states]
            ax.plot(times, values, lw=1.4, label=f"agent {i}")
        ax.set_ylabel("state" if dims == 1 else f"state, coordinate {d}")
        ax.grid(alpha=0.3)
    axes[0][0].set_title(title_of(trace, "agent states (shaded: graph disconnected)"))
    axes[-1][0].set_xlabel("time k (state X[k])")
    axes[0][0].legend(loc="best", fontsize="small", ncol=min(n, 4))
    fig.tight_layout()
    return fig


def plot_energy(plt, trace):
    steps = trace["steps"]
    ks = [s["k"] for s in steps]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    top.plot(ks, [s["supply_D"] for s in steps], color=DEFENDER, lw=1.6,
             label="supplied  kappa^D + rho^D k")
    top.plot(ks, [s["spent_D"] for s in steps], color=DEFENDER, lw=1.2, ls="--", label="spent")
    top.plot(ks, [s["wasted_D"] for s in steps], color="#7d3c98", lw=1.6, label="wasted")
    top.set_ylabel("defender energy")
    top.set_title(title_of(trace, "energy (cumulative)"))
    top.legend(loc="upper left", fontsize="small")
    top.grid(alpha=0.3)
    bottom.plot(ks, [s["supply_A"] for s in steps], color=ATTACKER, lw=1.6,
                label="supplied  kappa^A + rho^A k")
    bottom.plot(ks, [s["spent_A"] for s in steps], color=ATTACKER, lw=1.2, ls="--", label="spent")
    bottom.set_ylabel("attacker energy")
    bottom.set_xlabel("step k")
    bottom.legend(loc="upper left", fontsize="small")
    bottom.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def lanes_for(decisions):
    """Greedy interval colouring: overlapping windows get different lanes."""
    ends = []
    lanes = []
    for d in decisions:
        start, end = d["window"]
        for lane, last in enumerate(ends):
            if last < start:
                ends[lane] = end
                lanes.append(lane)
                break
        else:
            ends.append(end)
            lanes.append(len(ends) - 1)
    return lanes, max(len(ends), 1)


def raster_state(step, e):
    normal, strong, recover = e in step["normal"], e in step["strong"], e in step["recover"]
    if recover:
        if normal:
            return 3
        return 4 if strong else 5
    if strong:
        return 2
    return 1 if normal else 0


def plot_timeline(plt, trace, limit):
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    steps = trace["steps"][:limit]
    shown = len(steps)
    m = len(trace["header"]["edges"])
    per_player = {}
    for who in ("attacker", "defender"):
        ds = [d for d in trace["decisions"] if d["player"] == who and d["k"] < shown]
        per_player[who] = (ds,) + lanes_for(ds)
    lane_total = sum(count for _, _, count in per_player.values())
    fig, (top, bottom) = plt.subplots(
        2, 1, figsize=(max(8, shown * 0.22 + 2), 2.2 + 0.32 * lane_total + 0.35 * m + 1.2),
        sharex=True, gridspec_kw={"height_ratios": [0.5 + 0.32 * lane_total, 0.5 + 0.35 * m]})
    base = 0
    ticks, labels = [], []
    for who, colour in (("defender", DEFENDER), ("attacker", ATTACKER)):
        ds, lanes, count = per_player[who]
        for d, lane in zip(ds, lanes):
            y = base + lane
            w0, w1 = d["window"]
            c0, c1 = d["commit"]
            top.plot([w0, w1], [y, y], color=colour, lw=0.8, alpha=0.6)
            window_steps = list(range(w0, w1 + 1))
            committed = [k for k in window_steps if c0 <= k <= c1]
            rest = [k for k in window_steps if not c0 <= k <= c1]
            top.scatter(rest, [y] * len(rest), s=22, facecolors="white", edgecolors=colour,
                        linewidths=0.9, zorder=3)
            top.scatter(committed, [y] * len(committed), s=22, color=colour, zorder=3)
            top.scatter([d["k"]], [y], marker="|", s=120, color=colour, zorder=4)
        header = trace["header"].get(who, {})
        ticks.append(base + (count - 1) / 2)
        labels.append(f"{who}\nh={header.get('horizon', '?')}")
        base += count + 1
    top.set_yticks(ticks)
    top.set_yticklabels(labels, fontsize="small")
    top.set_ylim(-1, base - 0.5)
    top.set_title(title_of(trace, f"decisions and actions, steps 0..{shown - 1}")
                  + "\nopen: planned, filled: committed, bar: decision step", fontsize="medium")
    top.grid(axis="x", alpha=0.3)

    grid = [[raster_state(s, e) for s in steps] for e in range(m)]
    cmap = ListedColormap([c for _, c in RASTER_STATES])
    bottom.imshow(grid, aspect="auto", cmap=cmap, vmin=-0.5, vmax=len(RASTER_STATES) - 0.5,
                  interpolation="nearest", extent=(-0.5, shown - 0.5, m - 0.5, -0.5))
    edges = trace["header"]["edges"]
    bottom.set_yticks(range(m))
    bottom.set_yticklabels([f"e{e} ({u},{v})" for e, (u, v) in enumerate(edges)], fontsize="small")
    bottom.set_xlabel("step k")
    used = sorted({v for row in grid for v in row} | {1, 2, 3})
    bottom.legend(handles=[Patch(facecolor=RASTER_STATES[i][1], edgecolor="#555555",
                                 label=RASTER_STATES[i][0]) for i in used],
                  loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=3, fontsize="small")
    fig.tight_layout()
    return fig


def plot_clusters(plt, trace):
    steps = trace["steps"]
    header = trace["header"]
    n = header["agents"]
    edges = header["edges"]
    window = window_of(trace)
    ks = [s["k"] for s in steps]
    clusters = []
    for i, _ in enumerate(steps):
        union = set()
        for s in steps[max(0, i - window + 1): i + 1]:
            union.update(s["active"])
        clusters.append(len(set(components(n, edges, sorted(union)))))
    tol = (trace["summary"] or {}).get("cluster_tol")
    fig, ax = plt.subplots(figsize=(8, 4.2))
    ax.step(ks, [s["components"] for s in steps], where="post", color="#566573", lw=1.0,
            label="components of G^D_k")
    ax.step(ks, clusters, where="post", color=ATTACKER, lw=1.8,
            label=f"clusters (union over the last {window} steps)")
    if tol:
        ax.plot(ks, [state_groups(s["x"], tol) for s in steps], color="#2471a3", lw=1.2, ls="--",
                label=f"state groups (tolerance {tol:g})")
    ax.set_ylim(0.5, n + 0.5)
    ax.set_yticks(range(1, n + 1))
    ax.set_xlabel("step k")
    ax.set_ylabel("count")
    ax.set_title(title_of(trace, "clusters and components"))
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3, fontsize="small")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def main(argv):
    parser = argparse.ArgumentParser(description="Figures of a jamsim trace (PNG and SVG).")
    parser.add_argument("trace", help="trace file written by jamsim run (JSON Lines)")
    parser.add_argument("--out", required=True, help="directory for the figures (created)")
    parser.add_argument("--timeline-steps", type=int, default=40,
                        help="steps shown in the decision timeline (default 40)")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution (default 110)")
    args = parser.parse_args(argv)
    if args.timeline_steps < 1:
        parser.error("--timeline-steps must be at least 1")

    # The trace first: importing matplotlib takes seconds, bad input should not.
    try:
        trace = read_trace(args.trace)
    except TraceError as e:
        print(f"plot_trace.py: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_trace.py: matplotlib is required (Debian: apt install python3-matplotlib)",
              file=sys.stderr)
        return 1
    # Byte-stable SVG output: fixed ids, no creation date.
    matplotlib.rcParams["svg.hashsalt"] = "jamsim"
    matplotlib.rcParams["svg.fonttype"] = "none"
    try:
        os.makedirs(args.out, exist_ok=True)
        builders = {
            "states": lambda: plot_states(plt, trace),
            "energy": lambda: plot_energy(plt, trace),
            "timeline": lambda: plot_timeline(plt, trace, args.timeline_steps),
            "clusters": lambda: plot_clusters(plt, trace),
        }
        for name in FIGURES:
            fig = builders[name]()
            fig.savefig(os.path.join(args.out, name + ".png"), dpi=args.dpi,
                        metadata={"Software": None})
            fig.savefig(os.path.join(args.out, name + ".svg"), metadata={"Date": None})
            plt.close(fig)
    except (KeyError, TypeError, IndexError, ValueError) as e:
        print(f"plot_trace.py: {args.trace}: unexpected trace content: {e!r}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"plot_trace.py: cannot write into {args.out}: {e}", file=sys.stderr)
        return 1
    for name in FIGURES:
        print(os.path.join(args.out, name + ".png"))
        print(os.path.join(args.out, name + ".svg"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
