// What the selected decision (or peer/error event) says: its window, commit, plan, the opponent's
// moves it expected, its value and the planner's nodes. The edges it plans are listed by step.
function el(tag, text, cls) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (cls) e.className = cls;
  return e;
}

function list(v) {
  return Array.isArray(v) && v.length ? `{${v.join(', ')}}` : '{}';
}

function actionText(a) {
  if (!a || typeof a !== 'object') return String(a);
  const parts = [];
  if ('normal' in a) parts.push(`normal ${list(a.normal)}`);
  if ('strong' in a) parts.push(`strong ${list(a.strong)}`);
  if ('normal_nodes' in a) parts.push(`normal nodes ${list(a.normal_nodes)}`);
  if ('strong_nodes' in a) parts.push(`strong nodes ${list(a.strong_nodes)}`);
  if ('recover' in a) parts.push(`recover ${list(a.recover)}`);
  return parts.join(', ') || JSON.stringify(a);
}

function actionTable(title, actions, cls) {
  const box = el('div', undefined, cls);
  box.appendChild(el('h4', title));
  const table = el('table');
  for (const a of Array.isArray(actions) ? actions : []) {
    const tr = el('tr');
    tr.appendChild(el('td', `k = ${a && a.k}`));
    tr.appendChild(el('td', actionText(a)));
    table.appendChild(tr);
  }
  box.appendChild(table);
  return box;
}

// The edges a decision plans for step k (every edge it plans, if k is outside its commit).
export function plannedEdges(d, k) {
  const plan = Array.isArray(d.plan) ? d.plan : [];
  const at = plan.filter((a) => a && a.k === k);
  const use = at.length ? at : plan;
  const edges = new Set();
  for (const a of use)
    for (const f of ['normal', 'strong', 'recover'])
      for (const e of Array.isArray(a[f]) ? a[f] : []) edges.add(e);
  return edges;
}

export function showDecision(host, d) {
  host.replaceChildren();
  const facts = el('dl');
  const add = (name, value) => {
    facts.appendChild(el('dt', name));
    facts.appendChild(el('dd', value));
  };
  host.appendChild(el('h3', `${d.player}'s decision at k = ${d.k} (${d.strategy || 'unknown'})`));
  add('window', Array.isArray(d.window) ? `[${d.window.join(', ')}]` : '-');
  add('commit', `[${d.commit.join(', ')}]`);
  add('value', d.value === undefined ? '- (not a planner)' : String(d.value));
  add('nodes', d.nodes === undefined ? '-' : String(d.nodes));
  if (d.elapsed_ms !== undefined) add('elapsed', `${d.elapsed_ms} ms`);
  add('trace line', String(d.line));
  host.appendChild(facts);
  host.appendChild(actionTable('plan (committed steps)', d.plan, 'decision-plan'));
  if (d.expected) host.appendChild(actionTable("expected opponent's moves", d.expected, 'decision-expected'));
  host.appendChild(el('p', 'The edges it plans for the shown step are haloed in the network.', 'hint'));
}

export function showEvent(host, ev) {
  host.replaceChildren();
  host.appendChild(el('h3', `${ev.type} event at k = ${ev.k}`));
  const pre = el('pre', JSON.stringify(ev, (key, v) => (key === 'line' ? undefined : v), 2));
  host.appendChild(pre);
}
