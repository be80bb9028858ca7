// Where the agents are drawn: the header's `positions` when the trace has them, else a layout
// computed once and the same on every opening (no randomness): agents start on a circle in index
// order and a fixed number of Fruchterman-Reingold steps spread them along the edges.

function fromHeader(positions, n) {
  if (!Array.isArray(positions) || positions.length !== n) return null;
  const pts = [];
  for (const p of positions) {
    if (!Array.isArray(p) || typeof p[0] !== 'number' || typeof p[1] !== 'number') return null;
    pts.push([p[0], p[1]]);
  }
  return pts;
}

function circle(n) {
  const pts = [];
  for (let i = 0; i < n; ++i) {
    const a = (2 * Math.PI * i) / Math.max(n, 1) - Math.PI / 2;
    pts.push([Math.cos(a), Math.sin(a)]);
  }
  return pts;
}

function repel(pts, disp, kk) {
  const n = pts.length;
  for (let i = 0; i < n; ++i) {
    for (let j = i + 1; j < n; ++j) {
      const dx = pts[i][0] - pts[j][0];
      const dy = pts[i][1] - pts[j][1];
      const d2 = Math.max(dx * dx + dy * dy, 1e-6);
      const f = (kk * kk) / d2;
      disp[i][0] += dx * f;
      disp[i][1] += dy * f;
      disp[j][0] -= dx * f;
      disp[j][1] -= dy * f;
    }
  }
}

function attract(pts, edges, disp, kk) {
  for (const [u, v] of edges) {
    const dx = pts[u][0] - pts[v][0];
    const dy = pts[u][1] - pts[v][1];
    const d = Math.max(Math.sqrt(dx * dx + dy * dy), 1e-3);
    const f = d / kk;
    disp[u][0] -= dx * f;
    disp[u][1] -= dy * f;
    disp[v][0] += dx * f;
    disp[v][1] += dy * f;
  }
}

function forceLayout(n, edges) {
  const pts = circle(n);
  if (n <= 3 || edges.length === 0) return pts;
  const kk = Math.sqrt(4 / n);
  const iterations = n > 400 ? 60 : 200;
  let temp = 0.2;
  for (let it = 0; it < iterations; ++it) {
    const disp = pts.map(() => [0, 0]);
    repel(pts, disp, kk);
    attract(pts, edges, disp, kk);
    for (let i = 0; i < n; ++i) {
      const d = Math.max(Math.hypot(disp[i][0], disp[i][1]), 1e-9);
      const step = Math.min(d, temp);
      pts[i][0] += (disp[i][0] / d) * step;
      pts[i][1] += (disp[i][1] / d) * step;
    }
    temp *= 0.98;
  }
  return pts;
}

// Positions normalised to [0, 1] x [0, 1] (aspect kept), and where they came from.
export function layout(header, n, edges) {
  const given = fromHeader(header.positions, n);
  const pts = given || forceLayout(n, edges.filter(([u, v]) => u < n && v < n && u !== v));
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of pts) {
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  const span = Math.max(x1 - x0, y1 - y0, 1e-9);
  const ox = (span - (x1 - x0)) / 2;
  const oy = (span - (y1 - y0)) / 2;
  const norm = pts.map(([x, y]) => [(x - x0 + ox) / span, (y - y0 + oy) / span]);
  return { points: norm, source: given ? 'the trace header' : 'a computed layout' };
}
