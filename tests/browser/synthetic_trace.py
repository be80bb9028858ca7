"""Synthetic jamsim traces for the viewer's browser tests: a valid trace (docs/trace.md) of any
size, the same for the same arguments, without running the planner (a big run would take minutes).
Agents on a ring plus chords; each step jams and recovers a few edges by a fixed rule."""
import json
import math
import random


def _edges(agents, count, rnd):
    edges = [[i, (i + 1) % agents] for i in range(agents)]
    seen = {tuple(sorted(e)) for e in edges}
    while len(edges) < count:
        u, v = rnd.randrange(agents), rnd.randrange(agents)
        if u != v and tuple(sorted((u, v))) not in seen:
            seen.add(tuple(sorted((u, v))))
            edges.append([u, v])
    return edges[:count]


def _step(k, edges, x, rnd, totals, down_field):
    m = len(edges)
    normal = sorted(rnd.sample(range(m), min(m, 12)))
    strong = sorted(e for e in rnd.sample(range(m), min(m, 6)) if e not in normal)
    recover = sorted(set(rnd.sample(normal, min(len(normal), 4)) + rnd.sample(range(m), 2)))
    down = {e for e in normal if e not in recover} | set(strong)
    active = [e for e in range(m) if e not in down]
    totals["A"] += len(normal) + 2 * len(strong)
    totals["D"] += len(recover)
    totals["W"] += sum(1 for e in recover if e not in normal)
    for i in range(len(x)):
        x[i] = round(0.98 * x[i] + 0.02 * rnd.random(), 9)
    links = {"down": sorted(down)} if down_field else {"active": active}
    return {"type": "step", "k": k, "normal": normal, "strong": strong, "recover": recover,
            **links, "x": list(x), "z": round(sum(v * v for v in x), 6), "c": -1.0,
            "components": 1, "spent_A": float(totals["A"]), "spent_D": float(totals["D"]),
            "supply_A": 20.0 * (k + 1), "supply_D": 8.0 * (k + 1), "wasted_D": float(totals["W"])}


def _decision(k, player, horizon):
    plan = [{"k": j, "recover": [j % 7]} if player == "defender" else
            {"k": j, "normal": [j % 5], "strong": []} for j in range(k, k + horizon)]
    return {"type": "decision", "k": k, "player": player, "strategy": "scripted",
            "window": [k, k + horizon - 1], "commit": [k, k + horizon - 1], "plan": plan}


def _planar(x, dim):
    """States of dimension dim: agent i's state and its multiples, or the list itself for d = 1."""
    return list(x) if dim == 1 else [[round(v * (c + 1), 9) for c in range(dim)] for v in x]


def write(path, steps, agents, edge_count, seed=1, down_field=False, positions=False, dim=1):
    """Writes the trace; returns its size in bytes. down_field: step records name the edges that are
    down (`down`) instead of those that are up (`active`), as big graphs' traces may; positions: the
    header places the agents on a spiral; dim: the states' dimension."""
    rnd = random.Random(seed)
    edges = _edges(agents, edge_count, rnd)
    x = [round(rnd.uniform(0, 10), 9) for _ in range(agents)]
    player = {"strategy": "scripted", "horizon": 5, "schedule": {"period": 5, "offset": 0},
              "kappa": 20.0, "rho": 20.0}
    header = {"type": "header", "k": 0, "jamsim": "synthetic", "scenario": "synthetic",
              "scenario_path": "synthetic.yaml", "scenario_sha1": "0" * 40,
              "command": "tests/browser/synthetic_trace.py", "steps": steps, "agents": agents,
              "edges": edges, "dim": dim, "x0": _planar(x, dim), "mode": "edge", "link": "binary",
              "attacker": player, "defender": dict(player, kappa=8.0, rho=8.0)}
    if positions:
        header["positions"] = [[round(i * math.cos(i / 3), 3), round(i * math.sin(i / 3), 3)]
                               for i in range(agents)]
    totals = {"A": 0, "D": 0, "W": 0}
    size = 0
    with open(path, "w", encoding="utf-8") as out:
        def put(rec):
            nonlocal size
            line = json.dumps(rec, separators=(",", ":")) + "\n"
            size += len(line)
            out.write(line)
        put(header)
        for k in range(steps):
            if k % 5 == 0:
                put(_decision(k, "attacker", 5))
                put(_decision(k, "defender", 5))
            step = _step(k, edges, x, rnd, totals, down_field)
            step["x"] = _planar(step["x"], dim)
            put(step)
        put({"type": "summary", "k": steps, "steps": steps, "complete": True, "window": 10,
             "clusters": 1, "cluster_members": [list(range(agents))], "state_groups": 1,
             "state_group_members": [list(range(agents))], "cluster_tol": 1e-6,
             "x_final": _planar(x, dim),
             "spent_A": float(totals["A"]), "spent_D": float(totals["D"]),
             "wasted_D": float(totals["W"]),
             "decisions": {"attacker": (steps + 4) // 5, "defender": (steps + 4) // 5}})
    return size
