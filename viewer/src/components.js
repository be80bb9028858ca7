// Connected components of (V, E_k), with a union-find: the component index of each agent, numbered
// in order of each component's lowest agent.
export function components(n, edges, up) {
  const parent = new Int32Array(n);
  for (let i = 0; i < n; ++i) parent[i] = i;
  const find = (a) => {
    while (parent[a] !== a) {
      parent[a] = parent[parent[a]];
      a = parent[a];
    }
    return a;
  };
  for (let e = 0; e < edges.length; ++e) {
    if (!up(e)) continue;
    const [u, v] = edges[e];
    if (u >= n || v >= n) continue;
    const a = find(u);
    const b = find(v);
    if (a !== b) parent[Math.max(a, b)] = Math.min(a, b);
  }
  const id = new Int32Array(n);
  const seen = new Map();
  for (let i = 0; i < n; ++i) {
    const r = find(i);
    if (!seen.has(r)) seen.set(r, seen.size);
    id[i] = seen.get(r);
  }
  return { id, count: seen.size };
}
