// A trace (docs/trace.md) read into flat arrays the panels draw from: one entry per step record,
// the link state of every edge at every step in one byte array, the decisions per player, and the
// peer and error events. Records the page cannot use become readable problems, never a throw.
import { classifyEdges } from './edge_states.js';

function asList(value) {
  return Array.isArray(value) ? value : [];
}

// The state of agent i in one step's `x`: the number for d = 1, else the chosen dimension, or the
// Euclidean norm when `dim` is -1.
export function stateValue(x, i, dim) {
  const v = x[i];
  if (typeof v === 'number') return v;
  if (!Array.isArray(v)) return NaN;
  if (dim >= 0) return typeof v[dim] === 'number' ? v[dim] : NaN;
  let s = 0;
  for (const c of v) s += c * c;
  return Math.sqrt(s);
}

function readHeader(model, rec) {
  const h = rec;
  model.header = h;
  model.agents = Number.isInteger(h.agents) ? h.agents : 0;
  model.edges = asList(h.edges).map((e) => [e[0] | 0, e[1] | 0]);
  model.dim = Number.isInteger(h.dim) && h.dim > 0 ? h.dim : 1;
  model.x0 = asList(h.x0);
  if (model.agents <= 0) model.problems.push('the header has no agents: nothing to draw');
}

function addStep(model, rec, line) {
  if (!Array.isArray(rec.x)) {
    model.problems.push(`line ${line}: step ${rec.k} has no list \`x\`: skipped`);
    return;
  }
  model.stepRecords.push(rec);
}

function addDecision(model, rec, line) {
  const who = rec.player === 'attacker' || rec.player === 'defender' ? rec.player : null;
  if (!who || !Array.isArray(rec.commit) || rec.commit.length !== 2) {
    model.problems.push(`line ${line}: a decision without a player or a commit span: skipped`);
    return;
  }
  model.decisions.push({ ...rec, line, index: model.decisions.length });
}

const kinds = {
  header: (m, r) => readHeader(m, r),
  step: addStep,
  decision: addDecision,
  jam: () => {},
  recover: () => {},
  peer: (m, r, line) => m.events.push({ ...r, line }),
  error: (m, r, line) => m.events.push({ ...r, line }),
  summary: (m, r) => {
    m.summary = r;
  },
};

// Splits and parses the lines; returns the records with their line numbers.
export function parseLines(text, problems) {
  const records = [];
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; ++i) {
    const line = lines[i];
    if (line.trim() === '') continue;
    try {
      const rec = JSON.parse(line);
      if (rec === null || typeof rec !== 'object' || typeof rec.type !== 'string')
        problems.push(`line ${i + 1}: not a record with a string \`type\`: skipped`);
      else records.push({ rec, line: i + 1 });
    } catch (e) {
      problems.push(`line ${i + 1}: not JSON (${e.message}): skipped`);
    }
  }
  return records;
}

// Builds the model from the trace's text. Throws only when there is no header at all.
export function buildModel(text) {
  const model = {
    header: null,
    agents: 0,
    edges: [],
    dim: 1,
    x0: [],
    stepRecords: [],
    decisions: [],
    events: [],
    summary: null,
    problems: [],
    records: [],
  };
  const records = parseLines(text, model.problems);
  model.records = records;
  if (records.length === 0 || records[0].rec.type !== 'header')
    throw new Error('this is not a jamsim trace: its first record is not a header');
  for (const { rec, line } of records) {
    const add = kinds[rec.type];
    if (add) add(model, rec, line);
    else model.problems.push(`line ${line}: a \`${rec.type}\` record, which this page does not draw`);
  }
  finishSteps(model);
  return model;
}

// The per-step arrays: k, the series, the states and the edge-state bytes.
function finishSteps(model) {
  const recs = model.stepRecords;
  const n = recs.length;
  const m = model.edges.length;
  model.steps = n;
  model.k = new Float64Array(n);
  const series = ['z', 'c', 'components', 'spent_A', 'spent_D', 'supply_A', 'supply_D', 'wasted_D'];
  model.series = {};
  for (const s of series) model.series[s] = new Float64Array(n);
  model.edgeState = new Uint8Array(n * m);
  model.edgeUp = new Uint8Array(n * m);
  model.kIndex = new Map();
  for (let i = 0; i < n; ++i) {
    const r = recs[i];
    model.k[i] = Number(r.k);
    model.kIndex.set(Number(r.k), i);
    for (const s of series) model.series[s][i] = typeof r[s] === 'number' ? r[s] : NaN;
    const at = [i * m, (i + 1) * m];
    const err = classifyEdges(r, m, model.edgeState.subarray(...at), model.edgeUp.subarray(...at));
    if (err) model.problems.push(`step ${r.k}: ${err}`);
  }
  model.stateDims = model.dim;
}

// States of every agent at every step for one dimension choice (-1: the norm), as columns.
export function stateColumns(model, dim) {
  const cols = [];
  for (let a = 0; a < model.agents; ++a) {
    const col = new Float64Array(model.steps);
    for (let i = 0; i < model.steps; ++i) col[i] = stateValue(model.stepRecords[i].x, a, dim);
    cols.push(col);
  }
  return cols;
}

// The step index whose k is k, or the nearest one.
export function indexOfK(model, k) {
  if (model.kIndex.has(k)) return model.kIndex.get(k);
  let best = 0;
  for (let i = 0; i < model.steps; ++i) if (Math.abs(model.k[i] - k) < Math.abs(model.k[best] - k)) best = i;
  return best;
}
