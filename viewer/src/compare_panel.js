// The second trace: a file picker, the second run's network at the same step beside the first,
// and the first divergence written out and marked on the timeline.
import { NetworkView } from './network_view.js';
import { firstDivergence, describeDivergence, readTraceFile } from './compare.js';

export function setupCompare(viewer) {
  const input = document.getElementById('compare-file');
  const text = document.getElementById('compare-text');
  const canvas = document.getElementById('network-b');
  const state = { other: null, view: null };
  const open = (model) => {
    const same = model.agents === viewer.model.agents && model.edges.length === viewer.model.edges.length;
    const d = firstDivergence(viewer.model, model);
    text.textContent = describeDivergence(d) + (same ? '' : ' (the networks differ: the second is not drawn)');
    viewer.timeline.divergenceK = d && d.k !== undefined ? d.k : null;
    state.other = model;
    canvas.parentElement.hidden = !same;
    if (same) {
      state.view = new NetworkView(canvas, model, viewer.network.points);
      state.view.setDim(viewer.network.dim, viewer.network.range);
    }
    document.body.dataset.compared = d && d.k !== undefined ? String(d.k) : 'none';
    viewer.render();
  };
  input.addEventListener('change', () => {
    if (!input.files.length) return;
    readTraceFile(input.files[0]).then(open, (e) => {
      text.textContent = `${input.files[0].name}: ${e.message}`;
    });
  });
  return {
    open,
    draw(i) {
      if (state.view && state.other.steps) state.view.draw(Math.min(i, state.other.steps - 1));
    },
  };
}
