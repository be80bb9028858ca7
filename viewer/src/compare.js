// A second trace opened beside the first: where the two first diverge, record by record, ignoring
// what differs between two runs of the same thing (the header's command line and scenario path,
// decisions' wall times). `jamsim trace diff` is the command-line form.
import { buildModel } from './trace_model.js';

const IGNORED = { header: ['command', 'scenario_path'] };

function canonical(rec) {
  const skip = new Set([...(IGNORED[rec.type] || []), 'elapsed_ms']);
  const out = {};
  for (const key of Object.keys(rec)) if (!skip.has(key)) out[key] = rec[key];
  return out;
}

function differingFields(a, b) {
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  return [...keys].filter((key) => JSON.stringify(a[key]) !== JSON.stringify(b[key]));
}

// The header fields that differ (besides the ignored ones), and the first divergence after the
// header: so two runs of different scenarios still show where their runs part.
export function firstDivergence(a, b) {
  const ha = canonical(a.records[0].rec);
  const hb = canonical(b.records[0].rec);
  const header = differingFields(ha, hb);
  const n = Math.min(a.records.length, b.records.length);
  let lastK = 0;
  for (let i = 1; i < n; ++i) {
    const ra = canonical(a.records[i].rec);
    const rb = canonical(b.records[i].rec);
    if (typeof ra.k === 'number') lastK = ra.k;
    const fields = differingFields(ra, rb);
    if (fields.length)
      return { header, line: a.records[i].line, k: typeof ra.k === 'number' ? ra.k : lastK, type: ra.type, fields, a: ra, b: rb };
  }
  if (a.records.length === b.records.length) return header.length ? { header, type: 'none' } : null;
  const longer = a.records.length > n ? 'this' : 'the other';
  return { header, line: n + 1, k: lastK, type: 'end', fields: [], note: `${longer} trace has more records` };
}

export function describeDivergence(d) {
  if (!d) return 'The two traces agree record for record (command lines and wall times aside).';
  const head = d.header.length ? `The headers differ in ${d.header.join(', ')}. ` : '';
  if (d.type === 'none') return `${head}Every record after the header agrees.`;
  if (d.type === 'end') return `${head}The records agree up to line ${d.line - 1}; then ${d.note}.`;
  const show = (r) => d.fields.map((f) => `${f}: ${JSON.stringify(r[f])}`).join('; ');
  return `${head}First divergence at line ${d.line} (a ${d.type} record, k = ${d.k}). This trace: ${show(d.a)}. The other: ${show(d.b)}.`;
}

// Reads a trace file the user picked (works from file://: no fetch).
export function readTraceFile(file) {
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => {
      try {
        resolve(buildModel(String(reader.result)));
      } catch (e) {
        reject(e);
      }
    };
    reader.onerror = () => reject(new Error(`cannot read ${file.name}`));
    reader.readAsText(file);
  });
}
