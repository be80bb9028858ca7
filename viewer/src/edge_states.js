// The link state of each edge at a step, from the step record alone (docs/viewer.md):
//   up         not jammed, not recovered, up
//   normal     normally jammed and down
//   strong     strongly jammed and down
//   recovered  jammed, recovered, and up: the recovery restored it
//   wasted     recovered, but not down-and-recoverable: not jammed, or jammed and down all the same
//   jammed-up  jammed, not recovered, still up (a link model whose jamming does not take it down)
// A recovery of a jammed edge that is up counts as useful: the trace does not say whether the edge
// would have been up without it (the SINR model can leave it up), so on such a model the page can
// show "recovered" where the defender's `wasted_D` counted waste.
export const UP = 0;
export const NORMAL = 1;
export const STRONG = 2;
export const RECOVERED = 3;
export const WASTED = 4;
export const JAMMED_UP = 5;

export const STATE_NAMES = ['up', 'normal', 'strong', 'recovered', 'wasted', 'jammed-up'];
export const STATE_LABELS = [
  'up',
  'normally jammed (down)',
  'strongly jammed (down)',
  'normally jammed and recovered (up)',
  'recovered for nothing (wasted)',
  'jammed but still up',
];
// RGB, shared by the network, the raster and the legend.
export const STATE_RGB = [
  [154, 165, 177],
  [240, 150, 0],
  [215, 38, 61],
  [30, 120, 220],
  [142, 68, 173],
  [188, 189, 34],
];
export const STATE_CSS = STATE_RGB.map(([r, g, b]) => `rgb(${r},${g},${b})`);

function fill(flags, list, m) {
  if (!Array.isArray(list)) return false;
  for (const e of list) if (Number.isInteger(e) && e >= 0 && e < m) flags[e] = 1;
  return true;
}

// Writes the state of each of m edges into out and whether it is up into outUp; returns a
// problem's text, or null.
export function classifyEdges(rec, m, out, outUp) {
  const normal = new Uint8Array(m);
  const strong = new Uint8Array(m);
  const recover = new Uint8Array(m);
  const up = new Uint8Array(m);
  fill(normal, rec.normal, m);
  fill(strong, rec.strong, m);
  fill(recover, rec.recover, m);
  let problem = null;
  // Big graphs' step records may name the edges that are down instead of those that are up.
  if (Array.isArray(rec.active)) fill(up, rec.active, m);
  else if (Array.isArray(rec.down)) {
    up.fill(1);
    for (const e of rec.down) if (Number.isInteger(e) && e >= 0 && e < m) up[e] = 0;
  } else {
    problem = 'neither `active` nor `down`: edges drawn as up';
    up.fill(1);
  }
  outUp.set(up);
  for (let e = 0; e < m; ++e) {
    const jammed = normal[e] || strong[e];
    if (recover[e]) out[e] = jammed && up[e] ? RECOVERED : WASTED;
    else if (!jammed) out[e] = UP;
    else if (up[e]) out[e] = JAMMED_UP;
    else out[e] = strong[e] ? STRONG : NORMAL;
  }
  return problem;
}
