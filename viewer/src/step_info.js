// The facts of step k beside the network (how many edges are in each state, the components, both
// energy accounts) and the colour legend.
import { STATE_CSS, STATE_LABELS, STATE_NAMES } from './edge_states.js';

export function showLegend(host) {
  host.replaceChildren();
  STATE_LABELS.forEach((label, s) => {
    const item = document.createElement('span');
    item.className = 'legend-item';
    const sw = document.createElement('i');
    sw.style.background = STATE_CSS[s];
    item.append(sw, document.createTextNode(label));
    host.appendChild(item);
  });
  const plan = document.createElement('span');
  plan.className = 'legend-item';
  const halo = document.createElement('i');
  halo.className = 'halo';
  plan.append(halo, document.createTextNode('planned by the selected decision (halo)'));
  host.appendChild(plan);
}

function fmt(v) {
  return Number.isFinite(v) ? String(Math.round(v * 1e4) / 1e4) : '-';
}

export function showStepInfo(host, model, i, comp) {
  const m = model.edges.length;
  const counts = new Array(STATE_NAMES.length).fill(0);
  for (let e = 0; e < m; ++e) counts[model.edgeState[i * m + e]]++;
  const edges = STATE_NAMES.map((n, s) => (counts[s] ? `${counts[s]} ${n}` : null)).filter(Boolean);
  const s = model.series;
  const lines = [
    `edges: ${edges.join(', ') || 'none'}`,
    `components of (V, E_k): ${comp ? comp.count : '-'}`,
    `z = ${fmt(s.z[i])}, c = ${fmt(s.c[i])}`,
    `attacker spent ${fmt(s.spent_A[i])} of ${fmt(s.supply_A[i])}; defender spent ${fmt(s.spent_D[i])} of ${fmt(s.supply_D[i])}, wasted ${fmt(s.wasted_D[i])}`,
  ];
  if (comp && model.agents <= 40) {
    const groups = [];
    for (let a = 0; a < model.agents; ++a) (groups[comp.id[a]] ||= []).push(a);
    lines[1] += `: ${groups.map((g) => `{${g.join(', ')}}`).join(' ')}`;
  }
  host.textContent = lines.join('\n');
}
