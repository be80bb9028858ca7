// The network at step k on a canvas: each edge in its link state's colour (edge_states.js), each
// agent filled by its state after step k and ringed by its component's colour, the edges the
// selected decision plans for k under a halo.
import { STATE_CSS, UP, JAMMED_UP } from './edge_states.js';
import { viridis, categorical } from './colors.js';
import { components } from './components.js';
import { stateValue } from './trace_model.js';

const PAD = 18;

export class NetworkView {
  constructor(canvas, model, points) {
    this.canvas = canvas;
    this.model = model;
    this.points = points;
    this.dim = model.dim > 1 ? -1 : 0;
    this.highlight = null; // Set of edge indices
    this.range = [0, 1];
    this.resize();
  }

  setDim(dim, range) {
    this.dim = dim;
    this.range = range;
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    const w = this.canvas.clientWidth || 480;
    const h = this.canvas.clientHeight || 360;
    this.canvas.width = Math.round(w * ratio);
    this.canvas.height = Math.round(h * ratio);
    this.ratio = ratio;
    this.w = w;
    this.h = h;
  }

  // Where agent i is drawn, in CSS pixels from the canvas's top left.
  pos(i) {
    const side = Math.min(this.w, this.h) - 2 * PAD;
    const ox = (this.w - side) / 2;
    const oy = (this.h - side) / 2;
    const p = this.points[i] || [0.5, 0.5];
    return [ox + p[0] * side, oy + p[1] * side];
  }

  edgeMidpoint(e) {
    const [u, v] = this.model.edges[e];
    const a = this.pos(u);
    const b = this.pos(v);
    return [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  }

  nodeRadius() {
    const n = this.model.agents;
    return Math.max(3, Math.min(12, 120 / Math.sqrt(Math.max(n, 1))));
  }

  drawEdges(ctx, i) {
    const m = this.model.edges.length;
    const states = this.model.edgeState.subarray(i * m, (i + 1) * m);
    const thin = m > 150 ? 1 : 1.5;
    if (this.highlight) {
      ctx.strokeStyle = 'rgba(0, 200, 90, 0.45)';
      ctx.lineWidth = 14;
      ctx.beginPath();
      for (const e of this.highlight) this.segment(ctx, e);
      ctx.stroke();
    }
    // One path per state: six strokes a frame however many edges there are.
    for (let s = 0; s < STATE_CSS.length; ++s) {
      ctx.strokeStyle = STATE_CSS[s];
      ctx.lineWidth = s === UP || s === JAMMED_UP ? thin : thin * 2.5;
      ctx.beginPath();
      let any = false;
      for (let e = 0; e < m; ++e) {
        if (states[e] !== s) continue;
        this.segment(ctx, e);
        any = true;
      }
      if (any) ctx.stroke();
    }
  }

  segment(ctx, e) {
    const edge = this.model.edges[e];
    if (!edge) return;
    const a = this.pos(edge[0]);
    const b = this.pos(edge[1]);
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
  }

  drawNodes(ctx, i, comp) {
    const n = this.model.agents;
    const x = this.model.stepRecords[i].x;
    const r = this.nodeRadius();
    const [lo, hi] = this.range;
    const labels = n <= 40;
    ctx.font = `${Math.max(9, r)}px sans-serif`;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    for (let a = 0; a < n; ++a) {
      const [px, py] = this.pos(a);
      ctx.beginPath();
      ctx.arc(px, py, r, 0, 2 * Math.PI);
      ctx.fillStyle = viridis((stateValue(x, a, this.dim) - lo) / (hi - lo || 1));
      ctx.fill();
      ctx.lineWidth = Math.max(1.5, r / 4);
      ctx.strokeStyle = categorical(comp.id[a]);
      ctx.stroke();
      if (labels) {
        ctx.fillStyle = '#222';
        ctx.fillText(String(a), px, py - r - 7);
      }
    }
  }

  // Draws step index i; returns its components.
  draw(i) {
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    ctx.clearRect(0, 0, this.w, this.h);
    const m = this.model.edges.length;
    const up = this.model.edgeUp.subarray(i * m, (i + 1) * m);
    const comp = components(this.model.agents, this.model.edges, (e) => up[e] === 1);
    this.drawEdges(ctx, i);
    this.drawNodes(ctx, i, comp);
    return comp;
  }
}
