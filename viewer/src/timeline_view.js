// The decision timeline: a lane per player with a tick at each decision and a bar over its
// committed span, a lane of `peer` and `error` events, the cursor at k (an element over the canvas:
// a frame only moves it) and, when a second trace is open, the first divergence. Clicking a lane selects the decision (or event) there.
import { PLAYER_CSS } from './colors.js';

const LANES = ['attacker', 'defender', 'events'];
const LABEL_W = 70;

export class TimelineView {
  constructor(canvas, cursor, model) {
    this.canvas = canvas;
    this.cursor = cursor;
    this.drawn = null;
    this.model = model;
    this.view = [0, Math.max(model.steps - 1, 0)];
    this.selected = null;
    this.divergenceK = null;
    this.resize();
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    this.w = this.canvas.clientWidth || 600;
    this.h = this.canvas.clientHeight || 90;
    this.canvas.width = Math.round(this.w * ratio);
    this.canvas.height = Math.round(this.h * ratio);
    this.ratio = ratio;
  }

  setView(i0, i1) {
    this.view = [Math.max(0, i0), Math.min(this.model.steps - 1, i1)];
  }

  kRange() {
    const { k } = this.model;
    if (this.model.steps === 0) return [0, 0];
    return [k[this.view[0]], k[this.view[1]]];
  }

  xOf(step) {
    const [a, b] = this.kRange();
    return LABEL_W + ((step - a + 0.5) / (b - a + 1)) * (this.w - LABEL_W);
  }

  kAt(x) {
    const [a, b] = this.kRange();
    return Math.round(a + ((x - LABEL_W) / (this.w - LABEL_W)) * (b - a + 1) - 0.5);
  }

  laneTop(l) {
    return (l * this.h) / LANES.length;
  }

  // The decision or event under (x, y), or null.
  pick(x, y) {
    const lane = LANES[Math.min(Math.floor((y / this.h) * LANES.length), LANES.length - 1)];
    const k = this.kAt(x);
    if (lane === 'events') {
      let best = null;
      for (const ev of this.model.events)
        if (!best || Math.abs(ev.k - k) < Math.abs(best.k - k)) best = ev;
      return best && Math.abs(best.k - k) <= 2 ? { event: best } : null;
    }
    const mine = this.model.decisions.filter((d) => d.player === lane);
    const covering = mine.filter((d) => d.commit[0] <= k && k <= d.commit[1]);
    if (covering.length) return { decision: covering[covering.length - 1] };
    let best = null;
    for (const d of mine) if (!best || Math.abs(d.k - k) < Math.abs(best.k - k)) best = d;
    return best ? { decision: best } : null;
  }

  drawLanes(ctx) {
    ctx.font = '11px sans-serif';
    ctx.textBaseline = 'middle';
    for (let l = 0; l < LANES.length; ++l) {
      const top = this.laneTop(l);
      ctx.fillStyle = l % 2 ? '#f4f6f8' : '#eaeef2';
      ctx.fillRect(0, top, this.w, this.h / LANES.length);
      ctx.fillStyle = '#333';
      ctx.fillText(LANES[l], 4, top + this.h / LANES.length / 2);
    }
  }

  drawDecisions(ctx) {
    const laneH = this.h / LANES.length;
    for (const d of this.model.decisions) {
      const l = LANES.indexOf(d.player);
      const top = this.laneTop(l);
      const x0 = this.xOf(d.commit[0] - 0.5);
      const x1 = this.xOf(d.commit[1] + 0.5);
      ctx.fillStyle = PLAYER_CSS[d.player];
      ctx.globalAlpha = d === this.selected ? 0.9 : 0.35;
      ctx.fillRect(x0 + 1, top + laneH * 0.3, Math.max(x1 - x0 - 2, 1), laneH * 0.4);
      ctx.globalAlpha = 1;
      const xk = this.xOf(d.k - 0.5);
      ctx.fillRect(xk, top + 2, 2, laneH - 4);
      if (d === this.selected) {
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 2;
        ctx.strokeRect(x0 + 1, top + laneH * 0.3, Math.max(x1 - x0 - 2, 1), laneH * 0.4);
      }
    }
  }

  drawEvents(ctx) {
    const top = this.laneTop(2);
    const mid = top + this.h / LANES.length / 2;
    for (const ev of this.model.events) {
      const x = this.xOf(ev.k);
      ctx.fillStyle = ev.type === 'error' ? '#d62728' : '#555';
      ctx.beginPath();
      ctx.arc(x, mid, ev.type === 'error' ? 6 : 4, 0, 2 * Math.PI);
      ctx.fill();
    }
  }

  // The lanes are drawn again only when what they show changed.
  draw(i) {
    const key = [this.w, this.h, ...this.view, this.selected && this.selected.index, this.divergenceK].join();
    if (key !== this.drawn) this.drawStatic();
    this.drawn = key;
    if (this.model.steps > 0) {
      const x = this.xOf(this.model.k[i]);
      this.cursor.style.transform = `translateX(${x - 1}px)`;
    }
  }

  drawStatic() {
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    ctx.clearRect(0, 0, this.w, this.h);
    this.drawLanes(ctx);
    this.drawDecisions(ctx);
    this.drawEvents(ctx);
    if (this.divergenceK !== null) {
      ctx.fillStyle = '#e0119d';
      ctx.fillRect(this.xOf(this.divergenceK - 0.5) - 1, 0, 3, this.h);
    }
  }
}
