// The page `jamsim view` writes (docs/viewer.md): reads the trace embedded in the page, builds the
// panels and draws step k. Whatever goes wrong is shown as a message in the page, never a blank one.
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { buildModel, indexOfK } from './trace_model.js';
import { layout } from './layout.js';
import { NetworkView } from './network_view.js';
import { RasterView } from './raster_view.js';
import { TimelineView } from './timeline_view.js';
import { SeriesView } from './series_view.js';
import { StepControl, kFromHash } from './step_control.js';
import { showDecision, showEvent, plannedEdges } from './details_panel.js';
import { showSummary } from './summary_panel.js';
import { showLegend, showStepInfo } from './step_info.js';
import { setupCompare } from './compare_panel.js';
import { STATE_NAMES } from './edge_states.js';

const $ = (id) => document.getElementById(id);

function fatal(message) {
  const box = $('fatal');
  box.hidden = false;
  box.textContent = `This page cannot show the trace: ${message}`;
}

function problems(list) {
  if (!list.length) return;
  const box = $('problems');
  box.hidden = false;
  const shown = list.slice(0, 20).map((p) => `• ${p}`);
  if (list.length > 20) shown.push(`… and ${list.length - 20} more`);
  box.textContent = `Some records could not be drawn:\n${shown.join('\n')}`;
}

// Runs one panel's drawing; a panel that fails shows why instead of stopping the others.
function guarded(name, f) {
  try {
    f();
  } catch (e) {
    const box = $(`${name}-error`);
    if (box) {
      box.hidden = false;
      box.textContent = `The ${name} panel cannot be drawn: ${e.message}`;
    }
    if (!guarded.reported) console.warn(e);
    guarded.reported = true;
  }
}

function embedded(id) {
  const node = $(id);
  return node ? node.textContent : '';
}

class Viewer {
  constructor(model, scenarioText) {
    this.model = model;
    this.i = 0;
    this.selected = null;
    this.pending = false;
    const { points, source } = layout(model.header, model.agents, model.edges);
    $('layout-source').textContent = `positions: ${source}`;
    this.network = new NetworkView($('network'), model, points);
    this.raster = new RasterView($('raster'), $('raster-cursor'), model);
    this.timeline = new TimelineView($('timeline'), $('timeline-cursor'), model);
    this.series = new SeriesView($('series'), model, {
      onView: (min, max) => this.view(min, max),
      onPick: (k) => this.control.set(indexOfK(model, k)),
    });
    this.network.setDim(this.series.dim, this.series.stateRange());
    this.control = new StepControl(document, model, (i) => this.step(i));
    showSummary($('summary'), model, scenarioText);
    showLegend($('legend'));
    this.listen();
    this.setupDims();
  }

  listen() {
    $('timeline').addEventListener('click', (e) => {
      const hit = this.timeline.pick(e.offsetX, e.offsetY);
      if (hit && hit.decision) this.select(hit.decision);
      if (hit && hit.event) showEvent($('details'), hit.event);
    });
    $('raster').addEventListener('click', (e) => this.control.set(this.raster.indexAt(e.offsetX)));
    window.addEventListener('hashchange', () => this.fromHash());
    window.addEventListener('resize', () => {
      for (const v of [this.network, this.raster, this.timeline]) v.resize();
      this.series.resize();
      this.render();
    });
  }

  setupDims() {
    const sel = $('dim-select');
    if (this.model.dim <= 1) return;
    sel.hidden = false;
    const opts = [['-1', 'norm']];
    for (let j = 0; j < this.model.dim; ++j) opts.push([String(j), `dimension ${j}`]);
    for (const [v, t] of opts) sel.appendChild(new Option(t, v));
    sel.addEventListener('change', () => {
      this.series.setDim(Number(sel.value));
      this.network.setDim(this.series.dim, this.series.stateRange());
      this.render();
    });
  }

  fromHash() {
    const k = kFromHash(location.hash);
    if (k !== null && this.model.steps) this.control.set(indexOfK(this.model, k), { hash: false });
  }

  view(min, max) {
    const i0 = indexOfK(this.model, Math.ceil(min));
    const i1 = indexOfK(this.model, Math.floor(max));
    this.raster.setView(i0, i1);
    this.timeline.setView(i0, i1);
    this.request();
  }

  select(d) {
    this.selected = d;
    this.timeline.selected = d;
    showDecision($('details'), d);
    this.control.set(indexOfK(this.model, d.k));
  }

  step(i) {
    this.i = i;
    this.request();
  }

  request() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.render();
    });
  }

  render() {
    const i = this.i;
    const k = this.model.steps ? this.model.k[i] : 0;
    this.network.highlight = this.selected ? plannedEdges(this.selected, k) : null;
    let comp = null;
    guarded('network', () => {
      comp = this.network.draw(i);
    });
    guarded('raster', () => this.raster.draw(i));
    guarded('timeline', () => this.timeline.draw(i));
    guarded('series', () => this.series.draw(k));
    guarded('network', () => showStepInfo($('step-info'), this.model, i, comp));
    if (this.compare) guarded('compare', () => this.compare.draw(i));
  }
}

// What the browser tests and a curious user can ask the page (docs/viewer.md, "Testing hooks").
function api(v) {
  const m = v.model;
  return {
    model: m,
    index: () => v.i,
    k: () => (m.steps ? m.k[v.i] : null),
    setK: (k) => v.control.set(indexOfK(m, k)),
    renderNow: () => v.render(),
    // The steps the zoom shows, as step indices (the raster's and the timeline's range).
    viewRange: () => [...v.raster.view],
    timelineX: (k) => v.timeline.xOf(k),
    highlighted: () => (v.network.highlight ? [...v.network.highlight].sort((a, b) => a - b) : []),
    edgeState: (k, e) => STATE_NAMES[m.edgeState[indexOfK(m, k) * m.edges.length + e]],
    edgeMidpoint: (e) => v.network.edgeMidpoint(e),
    selectDecision: (n) => v.select(m.decisions[n]),
    decisionPosition: (n) => {
      const d = m.decisions[n];
      const lane = d.player === 'attacker' ? 0 : 1;
      return [v.timeline.xOf(d.k), v.timeline.laneTop(lane) + v.timeline.h / 6];
    },
    // Advances one step per animation frame and redraws every panel; resolves to the frames per
    // second seen and the mean time a redraw took.
    measureFps: (frames) =>
      new Promise((resolve) => {
        let n = 0;
        let busy = 0;
        const t0 = performance.now();
        const frame = () => {
          const s = performance.now();
          v.i = (v.i + 1) % Math.max(m.steps, 1);
          v.control.set(v.i, { hash: false });
          v.render();
          busy += performance.now() - s;
          if (++n < frames) requestAnimationFrame(frame);
          else resolve({ fps: (n * 1000) / (performance.now() - t0), renderMs: busy / n });
        };
        requestAnimationFrame(frame);
      }),
  };
}

function boot() {
  const t0 = performance.now();
  let model;
  try {
    model = buildModel(embedded('jamsim-trace'));
  } catch (e) {
    fatal(e.message);
    return;
  }
  const tModel = performance.now();
  problems(model.problems);
  if (!model.steps) {
    fatal('the trace has no step record: the run recorded no step');
    return;
  }
  let scenarioText = '';
  try {
    scenarioText = JSON.parse(embedded('jamsim-scenario') || '""');
  } catch (e) {
    scenarioText = '';
  }
  const v = new Viewer(model, scenarioText);
  $('title').textContent = `: ${model.header.scenario}`;
  document.title = `jamsim view: ${model.header.scenario}`;
  v.compare = setupCompare(v);
  window.jamsimView = api(v);
  v.control.set(0, { hash: false });
  v.fromHash();
  v.render();
  window.jamsimView.openMs = performance.now() - t0;
  window.jamsimView.modelMs = tModel - t0;
  window.jamsimView.readyAt = performance.now();
  document.body.dataset.ready = 'true';
}

window.addEventListener('error', (e) => fatal(e.message));
try {
  boot();
} catch (e) {
  fatal(e.message);
}
