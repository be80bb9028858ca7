#!/usr/bin/python3
"""Phase diagrams of a jamsim study, from its results file (docs/studies.md), as PNG and SVG.

    /usr/bin/python3 tools/plot_study.py RESULTS --x AXIS [--y AXIS] --metric M
        [--agg mean|median|max|frac-consensus] [--condition a|b] --out DIR [--name STEM] [--dpi D]

With --x and --y: a heatmap of the metric over the two axes, each cell aggregated over the ok runs
of its point(s) (replications, and every other axis), annotated with its value and its number of
runs; cells where condition (a) (or (b)) holds for every run outlined; cells with an `inconsistent`
verdict framed in red hatching and marked "!"; cells of invalid runs only greyed.
With --x only: a line of the aggregate over the axis, the min-max band and every run's value.

`--agg frac-consensus` is the fraction of a cell's ok runs that reached consensus: whose
`consensus_step` is non-empty (the state groups stay at 1 from some step to the end). --metric may
then be omitted (or be consensus_step).

Axis columns are the columns that are not among the known ones (run, replication, seed, status,
error, the metrics, wall_seconds); a manifest beside the results (RESULTS.json, or the results'
name with .json for its extension) that lists "axes" (and "random") is used when present.

Writes DIR/STEM.png and DIR/STEM.svg (STEM by default phase-METRIC-AGG-X-Y, or line-METRIC-AGG-X).
Needs pandas and matplotlib (Debian: python3-pandas, python3-matplotlib). Exit status: 0 ok,
2 bad input (unreadable or malformed results, a missing column, an unknown metric), 1 anything
else (a library missing, a figure that could not be written).
"""

import argparse
import csv
import json
import os
import re
import sys
import textwrap

BASE_COLUMNS = ("run", "replication", "seed", "status", "error")
NUMERIC_METRICS = ("steps", "clusters", "state_groups", "consensus_step", "z_final", "spent_A",
                   "spent_D", "wasted_D", "utility_A", "decisions_A", "decisions_D", "nodes_A",
                   "nodes_D", "predicted_clusters_max", "wall_seconds")
BOOLEAN_METRICS = ("condition_a", "condition_b")
KNOWN_COLUMNS = set(BASE_COLUMNS) | set(NUMERIC_METRICS) | set(BOOLEAN_METRICS) | {"verdict"}
METRICS = NUMERIC_METRICS + BOOLEAN_METRICS
STATUSES = ("ok", "invalid", "failed")
VERDICTS = ("consistent", "inconsistent", "not settled")
AGGREGATES = ("mean", "median", "max", "frac-consensus")
MAX_AXIS_VALUES = {"heatmap": 60, "line": 200}  # beyond these, annotations cannot be read

JSON_NUMBER = re.compile(r"-?(?:0|[1-9][0-9]*)(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?")
INCONSISTENT = "#d0021b"
CONDITION = "#0b2e8a"
INVALID = "#b8b8b8"
NO_VALUE = "#f2f2f2"


class InputError(Exception):
    pass


def number_or_none(text):
    """A JSON number's value, or None for anything else (a list, a string, empty)."""
    return float(text) if JSON_NUMBER.fullmatch(text) else None


def check_row(path, line, row):
    """Every field the plot reads has one of its documented forms."""
    if row["status"] not in STATUSES:
        raise InputError(f"{path}:{line}: column 'status': {row['status']!r} is not one of "
                         + ", ".join(STATUSES))
    for name in ("run", "replication"):
        if not re.fullmatch(r"0|[1-9][0-9]{0,17}", row[name]):
            raise InputError(f"{path}:{line}: column {name!r}: {row[name]!r} is not a run count "
                             "(an integer from 0)")
    for name in NUMERIC_METRICS:
        text = row.get(name)
        if text and number_or_none(text) is None:
            raise InputError(f"{path}:{line}: column {name!r}: {text!r} is not a number")
    for name in BOOLEAN_METRICS:
        text = row.get(name)
        if text and text not in ("true", "false"):
            raise InputError(f"{path}:{line}: column {name!r}: {text!r} is not true or false")
    verdict = row.get("verdict")
    if verdict and verdict not in VERDICTS:
        raise InputError(f"{path}:{line}: column 'verdict': {verdict!r} is not one of "
                         + ", ".join(VERDICTS))


def read_results(path):
    """The header and the rows (dicts of text) of a results file, every row checked."""
    try:
        handle = open(path, encoding="utf-8", newline="")
    except OSError as e:
        raise InputError(f"{path}: cannot read file: {e.strerror}")
    rows = []
    with handle:
        reader = csv.reader(handle, strict=True)
        try:
            header = next(reader, None)
            if header is None:
                raise InputError(f"{path}: empty results file (no header line)")
            if len(set(header)) != len(header):
                twice = sorted({h for h in header if header.count(h) > 1})
                raise InputError(f"{path}:1: column {twice[0]!r} appears twice in the header")
            for name in ("run", "replication", "status"):
                if name not in header:
                    raise InputError(f"{path}:1: no column {name!r} (is this a study's results?)")
            start = reader.line_num
            for fields in reader:
                if len(fields) != len(header):
                    raise InputError(f"{path}:{start + 1}: {len(fields)} fields where the header "
                                     f"has {len(header)}")
                row = dict(zip(header, fields))
                check_row(path, start + 1, row)
                rows.append(row)
                start = reader.line_num
        except csv.Error as e:
            raise InputError(f"{path}:{reader.line_num}: not CSV: {e}")
        except UnicodeDecodeError as e:
            raise InputError(f"{path}: not UTF-8 text: {e.reason} at byte {e.start}")
    if not rows:
        raise InputError(f"{path}: no runs (only a header line)")
    return header, rows


def manifest_names(manifest, entry):
    """The key paths a manifest lists under `entry`: names, objects with a key, or a map."""
    value = manifest.get(entry)
    if isinstance(value, dict):
        return list(value)
    if not isinstance(value, list):
        return None
    names = []
    for item in value:
        if isinstance(item, dict):
            item = item.get("key", item.get("path", item.get("name")))
        if not isinstance(item, str):
            return None
        names.append(item)
    return names


def split_random(others, rows):
    """Without a manifest: the columns that vary between the replications of one point are its
    random keys. Run ids put the replications innermost, so run - replication names the point."""
    points = {}
    for r in rows:
        point = int(r["run"]) - int(r["replication"])
        points.setdefault(point, []).append(r)
    varying = {c for c in others for group in points.values() if len({r[c] for r in group}) > 1}
    return [c for c in others if c not in varying], [c for c in others if c in varying], None


def classify_columns(path, header, rows):
    """(axes, random keys, manifest path or None): from the manifest if any, else by exclusion."""
    others = [h for h in header if h not in KNOWN_COLUMNS]
    candidates = [path + ".json", os.path.splitext(path)[0] + ".json"]
    for manifest_path in dict.fromkeys(candidates):
        if not os.path.isfile(manifest_path):
            continue
        try:
            with open(manifest_path, encoding="utf-8") as f:
                manifest = json.load(f)
        except (OSError, ValueError) as e:
            raise InputError(f"{manifest_path}: cannot read the manifest: {e}")
        axes = manifest_names(manifest, "axes") if isinstance(manifest, dict) else None
        if axes is None:
            print(f"plot_study.py: {manifest_path}: no list of \"axes\"; axis columns are the "
                  "columns of no known name", file=sys.stderr)
            return split_random(others, rows)
        random = manifest_names(manifest, "random") or []
        for name in axes + random:
            if name not in header:
                raise InputError(f"{path}: no column {name!r}, which {manifest_path} lists")
        return axes, [r for r in random if r not in axes], manifest_path
    return split_random(others, rows)


def axis_values(rows, name, args, kind):
    """The axis's distinct values in order, at most as many as a figure of `kind` can label."""
    values = sort_values([r[name] for r in rows])
    if len(values) > MAX_AXIS_VALUES[kind]:
        raise InputError(f"{args.results}: column {name!r} has {len(values)} values; a {kind} "
                         f"shows at most {MAX_AXIS_VALUES[kind]}")
    return values


def sort_values(texts):
    """Distinct axis values in order: numerically when all are numbers, else as text."""
    distinct = sorted(set(texts))
    if all(number_or_none(t) is not None for t in distinct):
        return sorted(distinct, key=lambda t: (float(t), t))
    return distinct


def format_value(v, agg):
    if agg == "frac-consensus":
        return f"{v:.2f}"
    if float(v).is_integer() and abs(v) < 1e6:
        return str(int(v))
    return f"{v:.3g}"


def safe_stem(text):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text)


def cell_summaries(pd, rows, keys, metric, agg, condition):
    """One summary per distinct value tuple of `keys`: the aggregate and the marks of the cell."""
    frame = pd.DataFrame(rows)
    cells = {}
    for point, group in frame.groupby(keys if len(keys) > 1 else keys[0], sort=False):
        point = point if isinstance(point, tuple) else (point,)
        ok = group[group["status"] == "ok"]
        if agg == "frac-consensus":
            values = (ok["consensus_step"] != "").astype(float)
        else:
            texts = ok[metric]
            values = texts[texts != ""].map(
                lambda t: 1.0 if t == "true" else 0.0 if t == "false" else float(t))
        value = None
        if len(values):
            value = {"mean": values.mean, "median": values.median, "max": values.max,
                     "frac-consensus": values.mean}[agg]()
        known = group[condition][group[condition] != ""] if condition in group else []
        cells[point] = {
            "value": None if value is None else float(value),
            "values": sorted(float(v) for v in values),
            "n": len(values), "ok": len(ok),
            "invalid": int((group["status"] == "invalid").sum()),
            "failed": int((group["status"] == "failed").sum()),
            "condition": len(known) > 0 and bool((known == "true").all()),
            "inconsistent": "verdict" in group and bool((group["verdict"] == "inconsistent").any()),
        }
    return cells


def cell_text(cell, agg):
    if cell["ok"] == 0 and cell["failed"] == 0:
        return f"invalid\nn={cell['invalid']}"
    head = "no value" if cell["value"] is None else format_value(cell["value"], agg)
    lines = [head, f"n={cell['n']}" + (f" of {cell['ok']}" if cell["n"] != cell["ok"] else "")]
    extra = [f"{cell[k]} {k}" for k in ("invalid", "failed") if cell[k]]
    if extra:
        lines.append("+" + ", ".join(extra))
    return "\n".join(lines)


def describe(rows, header_info, args, width):
    """Title lines: what is shown, what it is aggregated over, and the run counts."""
    axes, random, _ = header_info
    shown = [a for a in (args.x, args.y) if a]
    replications = len({r["replication"] for r in rows})
    over = [f"{replications} replication" + ("s" if replications != 1 else "")]
    for name in axes:
        if name not in shown:
            count = len({r[name] for r in rows})
            if count > 1:
                over.append(f"{name} ({count} values)")
    if random:
        over.append("random " + ", ".join(random))
    what = ("fraction of ok runs reaching consensus" if args.agg == "frac-consensus"
            else f"{args.agg} of {args.metric}")
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in STATUSES}
    tally = f"{len(rows)} runs: " + ", ".join(f"{counts[s]} {s}" for s in STATUSES)
    first = textwrap.fill(f"{what}, over {', '.join(over)}", width=int(width * 10))
    return f"{first}\n{os.path.basename(args.results)}  ({tally})"


def frame_hatched(ax, box, width, gid, transform=None, face="white"):
    """A red hatched frame, strips width = (wx, wy) wide, inside box = (x0, y0, w, h)."""
    from matplotlib.patches import Rectangle
    x0, y0, w, h = box
    wx, wy = width
    strips = [(x0, y0, w, wy), (x0, y0 + h - wy, w, wy), (x0, y0, wx, h), (x0 + w - wx, y0, wx, h)]
    for i, (sx, sy, sw, sh) in enumerate(strips):
        patch = Rectangle((sx, sy), sw, sh, facecolor=face, edgecolor=INCONSISTENT,
                          hatch="////", lw=0, zorder=4, transform=transform or ax.transData)
        patch.set_gid(f"{gid}-{i}")
        ax.add_patch(patch)


def legend_handles(condition, bar=False):
    from matplotlib.patches import Patch
    return [Patch(facecolor=CONDITION if bar else "white", edgecolor=CONDITION, lw=2,
                  label=f"condition ({condition}) holds for every run"),
            Patch(facecolor="white", edgecolor=INCONSISTENT, hatch="////",
                  label="! some run's verdict is inconsistent"),
            Patch(facecolor=INVALID, edgecolor="#555555", label="invalid runs only"),
            Patch(facecolor=NO_VALUE, edgecolor="#555555", label="no value")]


def draw_cell(ax, i, j, cell, args, colour):
    from matplotlib.patches import Rectangle
    invalid_only = cell["ok"] == 0 and cell["failed"] == 0
    face = INVALID if invalid_only else NO_VALUE if cell["value"] is None else colour(cell["value"])
    rect = Rectangle((i - 0.5, j - 0.5), 1, 1, facecolor=face, edgecolor="white", lw=1, zorder=1)
    rect.set_gid(f"cell-{i}-{j}" + ("-invalid" if invalid_only else ""))
    ax.add_patch(rect)
    r, g, b = face[:3] if isinstance(face, tuple) else (0.9, 0.9, 0.9)
    ink = "black" if 0.299 * r + 0.587 * g + 0.114 * b > 0.5 else "white"
    size = 8 if args.cells <= 64 else 6
    ax.text(i, j, cell_text(cell, args.agg), ha="center", va="center", fontsize=size, color=ink,
            zorder=5, linespacing=1.15)
    if cell["condition"]:
        outline = Rectangle((i - 0.44, j - 0.44), 0.88, 0.88, facecolor="none",
                            edgecolor=CONDITION, lw=2.2, zorder=3)
        outline.set_gid(f"condition-{args.condition}-{i}-{j}")
        ax.add_patch(outline)
    if cell["inconsistent"]:
        frame_hatched(ax, (i - 0.5, j - 0.5, 1, 1), (0.07, 0.07), f"inconsistent-{i}-{j}")
        ax.text(i + 0.36, j + 0.3, "!", ha="center", va="center", fontsize=size + 6,
                fontweight="bold", color=INCONSISTENT, zorder=6)


def plot_heatmap(plt, pd, rows, info, args):
    import matplotlib
    xs = axis_values(rows, args.x, args, "heatmap")
    ys = axis_values(rows, args.y, args, "heatmap")
    cells = cell_summaries(pd, rows, [args.x, args.y], args.metric, args.agg,
                           f"condition_{args.condition}")
    args.cells = len(xs) * len(ys)
    found = [c["value"] for c in cells.values() if c["value"] is not None]
    lo, hi = (0.0, 1.0) if args.agg == "frac-consensus" else (min(found, default=0.0),
                                                               max(found, default=1.0))
    norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi if hi > lo else lo + 1.0)
    cmap = matplotlib.colormaps["viridis"]
    fig, ax = plt.subplots(figsize=(max(6.5, 1.05 * len(xs) + 3.2), max(4.8, 0.85 * len(ys) + 3)))
    for i, xv in enumerate(xs):
        for j, yv in enumerate(ys):
            if (xv, yv) in cells:
                draw_cell(ax, i, j, cells[(xv, yv)], args, lambda v: cmap(norm(v)))
    ax.set_xlim(-0.5, len(xs) - 0.5)
    ax.set_ylim(-0.5, len(ys) - 0.5)
    ax.set_xticks(range(len(xs)))
    ax.set_xticklabels(xs, rotation=0 if max(map(len, xs)) < 6 else 30, fontsize="small")
    ax.set_yticks(range(len(ys)))
    ax.set_yticklabels(ys, fontsize="small")
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    ax.set_aspect("auto")
    ax.set_title(describe(rows, info, args, fig.get_figwidth()), fontsize="medium")
    bar = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax)
    bar.set_label("fraction" if args.agg == "frac-consensus" else f"{args.agg} of {args.metric}")
    ax.legend(handles=legend_handles(args.condition), loc="upper center",
              bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small")
    fig.tight_layout()
    return fig


def half_widths(positions):
    """For each position, the distance to the midpoints with its neighbours (1 when alone)."""
    gaps = [b - a for a, b in zip(positions, positions[1:])] or [2.0]
    return [((gaps[max(k - 1, 0)] if k > 0 else gaps[0]) / 2,
             (gaps[k] if k < len(gaps) else gaps[-1]) / 2) for k in range(len(positions))]


def mark_line_point(ax, k, p, span, cell, args):
    """The marks of one axis value in a line plot: grey when invalid only, a red hatched frame and
    "!" when inconsistent, a bar along the top when the condition holds, the run counts below."""
    from matplotlib.patches import Rectangle
    from matplotlib.transforms import blended_transform_factory
    top = blended_transform_factory(ax.transData, ax.transAxes)
    if cell["ok"] == 0 and cell["failed"] == 0:
        ax.axvspan(*span, color=INVALID, alpha=0.7, lw=0, zorder=0).set_gid(f"invalid-{k}")
    if cell["inconsistent"]:
        frame_hatched(ax, (span[0], 0, span[1] - span[0], 1), (0.06 * (span[1] - span[0]), 0.02),
                      f"inconsistent-{k}", transform=top, face="none")
        ax.text(p, 0.9, "!", transform=top, ha="center", fontsize=16, fontweight="bold",
                color=INCONSISTENT, zorder=6)
    if cell["condition"]:
        bar = Rectangle((span[0], 0.965), span[1] - span[0], 0.025, transform=top,
                        facecolor=CONDITION, lw=0, zorder=3)
        bar.set_gid(f"condition-{args.condition}-{k}")
        ax.add_patch(bar)
    ax.text(p, 0.02, cell_text(cell, args.agg).split("\n", 1)[-1], transform=top,
            ha="center", va="bottom", fontsize=7, color="#333333", zorder=5)


def plot_line(plt, pd, rows, info, args):
    xs = axis_values(rows, args.x, args, "line")
    numeric = all(number_or_none(v) is not None for v in xs)
    pos = [float(v) for v in xs] if numeric else list(range(len(xs)))
    cells = cell_summaries(pd, rows, [args.x], args.metric, args.agg, f"condition_{args.condition}")
    fig, ax = plt.subplots(figsize=(max(7.0, 0.6 * len(xs) + 3), 4.8))
    line_x, line_y, lo, hi = [], [], [], []
    widths = half_widths(pos)
    for k, (xv, (left, right)) in enumerate(zip(xs, widths)):
        cell, p = cells[(xv,)], pos[k]
        mark_line_point(ax, k, p, (p - 0.9 * left, p + 0.9 * right), cell, args)
        if cell["value"] is None:
            continue
        line_x.append(p)
        line_y.append(cell["value"])
        lo.append(cell["values"][0])
        hi.append(cell["values"][-1])
        if args.agg != "frac-consensus":
            ax.scatter([p] * len(cell["values"]), cell["values"], s=10, color="#7f8c8d",
                       alpha=0.6, zorder=2)
        ax.annotate(format_value(cell["value"], args.agg), (p, cell["value"]),
                    textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
    if args.agg != "frac-consensus":
        ax.fill_between(line_x, lo, hi, color="#2471a3", alpha=0.18, lw=0,
                        label="min-max over the runs")
    ax.plot(line_x, line_y, color="#2471a3", lw=1.8, marker="o", ms=4,
            label="fraction of ok runs reaching consensus" if args.agg == "frac-consensus"
            else f"{args.agg} of {args.metric}")
    if args.agg == "frac-consensus":
        ax.set_ylim(-0.15, 1.25)
    else:
        ax.margins(y=0.25)
    ax.set_xlim(pos[0] - widths[0][0], pos[-1] + widths[-1][1])
    ax.set_xticks(pos)
    ax.set_xticklabels(xs, rotation=0 if max(map(len, xs)) < 6 else 30, fontsize="small")
    ax.set_xlabel(args.x)
    ax.set_ylabel("fraction" if args.agg == "frac-consensus" else args.metric)
    ax.set_title(describe(rows, info, args, fig.get_figwidth()), fontsize="medium")
    ax.grid(alpha=0.3)
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(handles=handles + legend_handles(args.condition, bar=True)[:3], loc="upper center",
              bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small")
    fig.tight_layout()
    return fig


def check_request(args, header, info):
    """The columns the figure reads exist, and --x/--y are axes of the study."""
    axes, random, manifest = info
    for flag, name in (("--x", args.x), ("--y", args.y)):
        if name is None:
            continue
        if name not in header:
            known = ", ".join(axes + random) or "none"
            raise InputError(f"{args.results}: no column {name!r} for {flag} (axes: {known})")
        if name not in axes + random:
            source = manifest or "the columns of no known name"
            raise InputError(f"{args.results}: column {name!r} for {flag} is not an axis "
                             f"(axes, from {source}: {', '.join(axes + random) or 'none'})")
    if args.x == args.y:
        raise InputError(f"--x and --y are both {args.x!r}")
    needed = "consensus_step" if args.agg == "frac-consensus" else args.metric
    if needed not in header:
        raise InputError(f"{args.results}: no column {needed!r} (the study's metrics leave it out?)")
    for name, mark in ((f"condition_{args.condition}", "outlines"), ("verdict", "'!' marks")):
        if name not in header:
            print(f"plot_study.py: {args.results}: no column {name!r}: no {mark} drawn",
                  file=sys.stderr)


def parse_args(argv):
    parser = argparse.ArgumentParser(description="Phase diagrams of a jamsim study (PNG and SVG).")
    parser.add_argument("results", help="results file written by jamsim sweep (CSV)")
    parser.add_argument("--x", required=True, help="axis along the horizontal (a key path)")
    parser.add_argument("--y", help="axis along the vertical; without it, a line plot")
    parser.add_argument("--metric", help="metric column: " + ", ".join(METRICS))
    parser.add_argument("--agg", choices=AGGREGATES, default="mean",
                        help="aggregate of a cell's ok runs (default mean)")
    parser.add_argument("--condition", choices=("a", "b"), default="a",
                        help="the theory's condition whose cells are outlined (default a)")
    parser.add_argument("--out", required=True, help="directory for the figures (created)")
    parser.add_argument("--name", help="file name stem (default from metric, aggregate and axes)")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution (default 110)")
    args = parser.parse_args(argv)
    if args.agg == "frac-consensus":
        if args.metric not in (None, "consensus_step"):
            parser.error("--agg frac-consensus counts the runs with a consensus_step; "
                         "--metric must be consensus_step or omitted")
        args.metric = "consensus_step"
    elif args.metric is None:
        parser.error("--metric is required (unless --agg frac-consensus)")
    elif args.metric not in METRICS:
        parser.error(f"unknown metric {args.metric!r} (known: {', '.join(METRICS)})")
    if args.dpi < 10 or args.dpi > 1000:
        parser.error("--dpi must be between 10 and 1000")
    if args.name is None:
        what = "consensus" if args.agg == "frac-consensus" else args.metric
        parts = ["phase" if args.y else "line", what, args.agg, args.x] + ([args.y] if args.y else [])
        args.name = "-".join(parts)
    args.name = safe_stem(args.name)
    return args


def save(fig, out, name, dpi):
    """Each file is written beside its final name and renamed: no half-written figure remains."""
    paths = []
    for ext, options in (("png", {"dpi": dpi, "metadata": {"Software": None}}),
                         ("svg", {"metadata": {"Date": None}})):
        final = os.path.join(out, f"{name}.{ext}")
        partial = final + ".partial"
        try:
            fig.savefig(partial, format=ext, **options)
            os.replace(partial, final)
        finally:
            if os.path.exists(partial):
                os.remove(partial)
        paths.append(final)
    return paths


def main(argv):
    args = parse_args(argv)
    # The input first: importing pandas and matplotlib takes seconds, bad input should not.
    try:
        header, rows = read_results(args.results)
        info = classify_columns(args.results, header, rows)
        check_request(args, header, info)
    except InputError as e:
        print(f"plot_study.py: {e}", file=sys.stderr)
        return 2
    try:
        import pandas as pd
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"plot_study.py: {e.name} is required (Debian: apt install python3-pandas "
              "python3-matplotlib)", file=sys.stderr)
        return 1
    # Byte-stable SVG output: fixed ids, no creation date.
    matplotlib.rcParams["svg.hashsalt"] = "jamsim"
    matplotlib.rcParams["svg.fonttype"] = "none"
    try:
        fig = (plot_heatmap if args.y else plot_line)(plt, pd, rows, info, args)
    except InputError as e:
        print(f"plot_study.py: {e}", file=sys.stderr)
        return 2
    try:
        os.makedirs(args.out, exist_ok=True)
        paths = save(fig, args.out, args.name, args.dpi)
    except OSError as e:
        print(f"plot_study.py: cannot write into {args.out}: {e}", file=sys.stderr)
        return 1
    finally:
        plt.close(fig)
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
