// The step control: slider, previous/next, play/pause at a chosen speed, the arrow keys (Shift:
// ten steps; Home/End; space plays), and the step in the URL fragment (`#k=42`), written a moment
// after the step stops changing so playing does not flood the browser's history.
export function kFromHash(hash) {
  const m = /(?:^#|&)k=(-?\d+)/.exec(hash || '');
  return m ? Number(m[1]) : null;
}

export class StepControl {
  constructor(root, model, onStep) {
    this.model = model;
    this.onStep = onStep;
    this.i = 0;
    this.timer = null;
    this.hashTimer = null;
    this.slider = root.querySelector('#step-slider');
    this.label = root.querySelector('#step-label');
    this.play = root.querySelector('#step-play');
    this.speed = root.querySelector('#step-speed');
    this.slider.min = 0;
    this.slider.max = Math.max(model.steps - 1, 0);
    this.slider.addEventListener('input', () => this.set(Number(this.slider.value)));
    root.querySelector('#step-prev').addEventListener('click', () => this.set(this.i - 1));
    root.querySelector('#step-next').addEventListener('click', () => this.set(this.i + 1));
    this.play.addEventListener('click', () => this.toggle());
    this.speed.addEventListener('change', () => this.timer && this.start());
    document.addEventListener('keydown', (e) => this.key(e));
  }

  key(e) {
    const tag = e.target && e.target.tagName;
    if (e.target === this.slider || tag === 'SELECT' || tag === 'TEXTAREA') return;
    if (tag === 'INPUT' && e.target.type !== 'range') return;
    const big = e.shiftKey ? 10 : 1;
    const moves = {
      ArrowLeft: () => this.set(this.i - big),
      ArrowRight: () => this.set(this.i + big),
      Home: () => this.set(0),
      End: () => this.set(this.model.steps - 1),
      ' ': () => this.toggle(),
    };
    if (!moves[e.key]) return;
    e.preventDefault();
    moves[e.key]();
  }

  set(i, { hash = true } = {}) {
    const n = this.model.steps;
    const j = Math.min(Math.max(Math.round(i), 0), Math.max(n - 1, 0));
    this.i = j;
    this.slider.value = String(j);
    const k = n ? this.model.k[j] : 0;
    this.label.textContent = n ? `k = ${k}  (step ${j + 1} of ${n})` : 'no steps';
    this.label.dataset.k = String(k);
    if (hash) this.writeHash(k);
    this.onStep(j);
  }

  writeHash(k) {
    clearTimeout(this.hashTimer);
    this.hashTimer = setTimeout(() => {
      try {
        history.replaceState(null, '', `#k=${k}`);
      } catch (err) {
        location.hash = `k=${k}`;
      }
    }, 250);
  }

  toggle() {
    if (this.timer) this.stop();
    else this.start();
  }

  start() {
    this.stop();
    if (this.i >= this.model.steps - 1) this.set(0);
    const perSecond = Number(this.speed.value) || 10;
    this.play.textContent = 'pause';
    let last = performance.now();
    let carry = 0;
    const tick = (now) => {
      carry += ((now - last) / 1000) * perSecond;
      last = now;
      const whole = Math.floor(carry);
      carry -= whole;
      if (whole) this.set(this.i + whole);
      if (this.i >= this.model.steps - 1) return this.stop();
      this.timer = requestAnimationFrame(tick);
    };
    this.timer = requestAnimationFrame(tick);
  }

  stop() {
    if (this.timer) cancelAnimationFrame(this.timer);
    this.timer = null;
    this.play.textContent = 'play';
  }
}
