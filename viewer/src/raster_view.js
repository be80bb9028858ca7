// The per-edge raster: one row per edge, one column per step, each cell in its link state's colour
// (the network's colours). The image is made once and drawn again only when the step range changes
// (it follows the time series' zoom); a frame only moves the cursor, an element over the canvas.
import { STATE_RGB } from './edge_states.js';

const MAX_COLUMNS = 4096;
const MAX_ROWS = 1024;

export class RasterView {
  constructor(canvas, cursor, model) {
    this.canvas = canvas;
    this.cursor = cursor;
    this.stale = true;
    this.model = model;
    this.view = [0, Math.max(model.steps - 1, 0)];
    this.image = this.makeImage();
    this.resize();
  }

  makeImage() {
    const { steps, edges, edgeState } = this.model;
    const m = edges.length;
    const cols = Math.max(1, Math.min(steps, MAX_COLUMNS));
    const rows = Math.max(1, Math.min(m, MAX_ROWS));
    const off = document.createElement('canvas');
    off.width = cols;
    off.height = rows;
    const ctx = off.getContext('2d');
    const img = ctx.createImageData(cols, rows);
    for (let c = 0; c < cols; ++c) {
      const i = Math.floor((c * steps) / cols);
      for (let r = 0; r < rows; ++r) {
        const e = Math.floor((r * m) / rows);
        const rgb = m > 0 && steps > 0 ? STATE_RGB[edgeState[i * m + e]] : [255, 255, 255];
        const o = 4 * (r * cols + c);
        img.data[o] = rgb[0];
        img.data[o + 1] = rgb[1];
        img.data[o + 2] = rgb[2];
        img.data[o + 3] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
    return off;
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    this.w = this.canvas.clientWidth || 600;
    this.h = this.canvas.clientHeight || 160;
    this.canvas.width = Math.round(this.w * ratio);
    this.canvas.height = Math.round(this.h * ratio);
    this.ratio = ratio;
    this.stale = true;
  }

  setView(i0, i1) {
    this.view = [Math.max(0, i0), Math.min(this.model.steps - 1, i1)];
    this.stale = true;
  }

  // The step index under a CSS x position.
  indexAt(x) {
    const [a, b] = this.view;
    return Math.round(a + (x / this.w) * (b - a + 1) - 0.5);
  }

  xOf(i) {
    const [a, b] = this.view;
    return ((i - a + 0.5) / (b - a + 1)) * this.w;
  }

  drawImage() {
    const ctx = this.canvas.getContext('2d');
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.clearRect(0, 0, this.w, this.h);
    const steps = Math.max(this.model.steps, 1);
    const cols = this.image.width;
    const [a, b] = this.view;
    const sx = (a * cols) / steps;
    const sw = Math.max(((b - a + 1) * cols) / steps, 1e-3);
    ctx.drawImage(this.image, sx, 0, sw, this.image.height, 0, 0, this.w, this.h);
  }

  draw(i) {
    if (this.stale) this.drawImage();
    this.stale = false;
    const x = this.xOf(i);
    this.cursor.style.display = x >= 0 && x <= this.w ? 'block' : 'none';
    this.cursor.style.transform = `translateX(${x - 1}px)`;
  }
}
