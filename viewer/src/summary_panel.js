// The summary: the header's scenario facts and the run's outcome (clusters, state groups, final
// states, energy, waste, decisions), or why there is none.
function row(table, name, value) {
  const tr = document.createElement('tr');
  const th = document.createElement('th');
  th.textContent = name;
  const td = document.createElement('td');
  td.textContent = value;
  tr.append(th, td);
  table.appendChild(tr);
}

function sets(v) {
  return Array.isArray(v) ? v.map((s) => `{${Array.isArray(s) ? s.join(', ') : s}}`).join(' ') : '-';
}

function player(p) {
  if (!p || typeof p !== 'object') return '-';
  const s = p.schedule ? JSON.stringify(p.schedule) : '-';
  return `${p.strategy}, horizon ${p.horizon}, schedule ${s}, κ ${p.kappa}, ρ ${p.rho}`;
}

function fmt(v) {
  return typeof v === 'number' ? String(Math.round(v * 1e6) / 1e6) : v === undefined ? '-' : String(v);
}

export function showSummary(host, model, scenarioText) {
  host.replaceChildren();
  const h = model.header;
  const t = document.createElement('table');
  row(t, 'scenario', `${h.scenario} (${h.scenario_path})`);
  row(t, 'jamsim', `${h.jamsim}, scenario sha1 ${h.scenario_sha1}`);
  row(t, 'network', `${model.agents} agents, ${model.edges.length} edges, d = ${model.dim}, ${h.mode} mode, ${h.link} links`);
  row(t, 'steps', `${h.steps} planned, ${model.steps} recorded`);
  row(t, 'attacker', player(h.attacker));
  row(t, 'defender', player(h.defender));
  if (Array.isArray(h.overrides)) row(t, 'overrides', h.overrides.map((o) => `${o.key}=${o.value}`).join(' '));
  const s = model.summary;
  if (s) {
    row(t, 'outcome', s.complete === false ? 'the run stopped on an error' : 'complete');
    row(t, 'clusters', `${s.clusters}: ${sets(s.cluster_members)} (union of the last ${s.window} steps' graphs)`);
    row(t, 'state groups', `${s.state_groups}: ${sets(s.state_group_members)} (tolerance ${s.cluster_tol})`);
    row(t, 'final states', Array.isArray(s.x_final) ? s.x_final.map((x) => (Array.isArray(x) ? `(${x.map(fmt).join(', ')})` : fmt(x))).join(', ') : '-');
    row(t, 'energy', `attacker spent ${fmt(s.spent_A)}, defender spent ${fmt(s.spent_D)}, of which wasted ${fmt(s.wasted_D)}`);
    if (s.decisions) row(t, 'decisions', `attacker ${s.decisions.attacker}, defender ${s.decisions.defender}`);
  } else {
    row(t, 'outcome', 'no summary record: the run did not finish (killed, or still running)');
  }
  for (const ev of model.events.filter((e) => e.type === 'error')) row(t, 'error', `k = ${ev.k}: ${ev.message}`);
  host.appendChild(t);
  if (scenarioText) {
    const d = document.createElement('details');
    const sm = document.createElement('summary');
    sm.textContent = 'scenario file';
    const pre = document.createElement('pre');
    pre.textContent = scenarioText;
    d.append(sm, pre);
    host.appendChild(d);
  }
}
