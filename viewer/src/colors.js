// Colour scales: a viridis ramp for agents' states and a categorical palette for components.
const VIRIDIS = [
  [68, 1, 84],
  [59, 82, 139],
  [33, 145, 140],
  [94, 201, 98],
  [253, 231, 37],
];

// t in [0, 1] to a CSS colour on the ramp (NaN: grey).
export function viridis(t) {
  if (!Number.isFinite(t)) return 'rgb(200,200,200)';
  const u = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(u), VIRIDIS.length - 2);
  const f = u - i;
  const c = VIRIDIS[i].map((a, j) => Math.round(a + (VIRIDIS[i + 1][j] - a) * f));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

export const CATEGORICAL = [
  '#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd',
  '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf',
];

export function categorical(i) {
  return CATEGORICAL[i % CATEGORICAL.length];
}

export const PLAYER_CSS = { attacker: '#c0392b', defender: '#2471a3' };
