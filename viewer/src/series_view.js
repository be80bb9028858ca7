// The time series (uPlot): every agent's state, z_k and c_k, and both players' spent energy and
// supply with the defender's waste. A cursor line marks k. Drag on a chart to zoom the step axis,
// the mouse wheel zooms around the pointer, Shift+wheel pans, a double click shows every step; the
// charts, the raster and the timeline share the zoom. A click sets k.
import uPlot from 'uplot';
import { categorical, PLAYER_CSS } from './colors.js';
import { stateColumns } from './trace_model.js';

export const MAX_STATE_SERIES = 64;
// Past this many steps a chart shows each bucket of steps by its minimum and its maximum (the
// envelope a line through every step would fill), so a long run draws as fast as a short one.
export const MAX_POINTS = 4000;

function bucketSize(n) {
  return n > MAX_POINTS ? Math.ceil((2 * n) / MAX_POINTS) : 1;
}

// The x values of the buckets: each bucket's first and last step.
function bucketX(x, b) {
  if (b === 1) return Array.from(x);
  const out = [];
  for (let i = 0; i < x.length; i += b) out.push(x[i], x[Math.min(i + b, x.length) - 1]);
  return out;
}

// A series by buckets: each bucket's minimum at its first step, its maximum at its last.
function bucketed(col, b) {
  if (b === 1) return Array.from(col);
  const out = [];
  for (let i = 0; i < col.length; i += b) {
    let lo = Infinity;
    let hi = -Infinity;
    for (let j = i; j < Math.min(i + b, col.length); ++j) {
      if (col[j] < lo) lo = col[j];
      if (col[j] > hi) hi = col[j];
    }
    out.push(Number.isFinite(lo) ? lo : null, Number.isFinite(hi) ? hi : null);
  }
  return out;
}

function width(el) {
  return Math.max(el.clientWidth || 600, 200);
}

export class SeriesView {
  constructor(host, model, { onView, onPick }) {
    this.host = host;
    this.model = model;
    this.onView = onView;
    this.onPick = onPick;
    this.plots = [];
    this.cursors = [];
    this.syncing = false;
    this.bucket = bucketSize(model.steps);
    this.x = bucketX(model.k, this.bucket);
    this.dim = model.dim > 1 ? -1 : 0;
    this.build();
  }

  columns() {
    if (this.cached !== this.dim) this.cols = stateColumns(this.model, this.dim);
    this.cached = this.dim;
    return this.cols;
  }

  stateData() {
    const cols = this.columns().slice(0, MAX_STATE_SERIES);
    return cols.map((c) => bucketed(c, this.bucket));
  }

  // The min and max state over the run for the chosen dimension (the network's colour scale).
  stateRange() {
    let lo = Infinity;
    let hi = -Infinity;
    for (const c of this.columns())
      for (const v of c)
        if (Number.isFinite(v)) {
          lo = Math.min(lo, v);
          hi = Math.max(hi, v);
        }
    return Number.isFinite(lo) ? [lo, hi] : [0, 1];
  }

  specs() {
    const s = this.model.series;
    const states = this.stateData();
    return [
      {
        title: this.model.dim > 1 ? `states (${this.dim < 0 ? 'norm' : 'dimension ' + this.dim})` : 'states x_i',
        series: states.map((_, a) => ({ label: `x${a}`, stroke: categorical(a), width: 1 })),
        data: states,
      },
      {
        title: 'disagreement z and group index c',
        series: [
          { label: 'z', stroke: '#333', width: 1.5, scale: 'z' },
          { label: 'c', stroke: '#e67e22', width: 1.5, scale: 'c' },
        ],
        data: [bucketed(s.z, this.bucket), bucketed(s.c, this.bucket)],
        axes: [{ scale: 'z' }, { scale: 'c', side: 1 }],
      },
      {
        title: 'energy: spent and supply (cumulative), defender waste',
        series: [
          { label: 'spent A', stroke: PLAYER_CSS.attacker, width: 1.5 },
          { label: 'supply A', stroke: PLAYER_CSS.attacker, dash: [4, 4], width: 1 },
          { label: 'spent D', stroke: PLAYER_CSS.defender, width: 1.5 },
          { label: 'supply D', stroke: PLAYER_CSS.defender, dash: [4, 4], width: 1 },
          { label: 'wasted D', stroke: '#8e44ad', width: 2 },
        ],
        data: ['spent_A', 'supply_A', 'spent_D', 'supply_D', 'wasted_D'].map((f) => bucketed(s[f], this.bucket)),
      },
    ];
  }

  build() {
    for (const p of this.plots) p.destroy();
    this.host.replaceChildren();
    this.plots = [];
    this.cursors = [];
    for (const spec of this.specs()) this.plots.push(this.plot(spec));
  }

  plot(spec) {
    const box = document.createElement('div');
    box.className = 'series-chart';
    this.host.appendChild(box);
    const axes = [{}, ...(spec.axes || [{}])];
    const opts = {
      title: spec.title,
      width: width(this.host),
      height: 150,
      scales: { x: { time: false } },
      legend: { show: spec.series.length <= 12 },
      cursor: { sync: { key: 'jamsim-steps' }, drag: { x: true, y: false } },
      series: [{ label: 'k' }, ...spec.series],
      axes,
      hooks: { setScale: [(u, key) => key === 'x' && this.scaled(u)] },
    };
    const u = new uPlot(opts, [this.x, ...spec.data], box);
    u.jamsimWidth = u.over.clientWidth;
    const line = document.createElement('div');
    line.className = 'series-cursor';
    u.over.appendChild(line);
    this.cursors.push(line);
    this.listen(u);
    return u;
  }

  listen(u) {
    let down = null;
    u.over.addEventListener('mousedown', (e) => {
      down = [e.clientX, e.clientY];
    });
    u.over.addEventListener('mouseup', (e) => {
      if (down && Math.abs(e.clientX - down[0]) < 4) this.onPick(Math.round(u.posToVal(e.offsetX, 'x')));
      down = null;
    });
    u.over.addEventListener('dblclick', () => this.zoom(this.x[0], this.x[this.x.length - 1]));
    u.over.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        const { min, max } = u.scales.x;
        const span = max - min;
        if (e.shiftKey) {
          const d = (Math.sign(e.deltaY || e.deltaX) * span) / 10;
          this.zoom(min + d, max + d);
          return;
        }
        const at = u.posToVal(e.offsetX, 'x');
        const f = e.deltaY < 0 ? 0.8 : 1.25;
        this.zoom(at - (at - min) * f, at + (max - at) * f);
      },
      { passive: false },
    );
  }

  zoom(min, max) {
    const lo = this.x[0];
    const hi = this.x[this.x.length - 1];
    const span = Math.max(max - min, 4);
    let a = Math.max(lo, min);
    let b = Math.min(hi, a + span);
    a = Math.max(lo, b - span);
    this.plots[0].setScale('x', { min: a, max: b });
  }

  scaled(u) {
    if (this.syncing) return;
    this.syncing = true;
    const { min, max } = u.scales.x;
    for (const p of this.plots) if (p !== u) p.setScale('x', { min, max });
    this.syncing = false;
    this.onView(min, max);
  }

  setDim(dim) {
    this.dim = dim;
    this.build();
  }

  resize() {
    for (const p of this.plots) {
      p.setSize({ width: width(this.host), height: 150 });
      p.jamsimWidth = p.over.clientWidth;
    }
  }

  // Moves the cursor lines to step k: no chart is redrawn.
  draw(k) {
    for (let j = 0; j < this.plots.length; ++j) {
      const u = this.plots[j];
      const x = u.valToPos(k, 'x');
      const line = this.cursors[j];
      const inside = x >= 0 && x <= u.jamsimWidth;
      line.style.display = inside ? 'block' : 'none';
      line.style.transform = `translateX(${x}px)`;
    }
  }
}
