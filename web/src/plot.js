// The plot under the timeline: pitch, roll and stability margin (deg) against time (s), drawn on a 2D
// canvas, with a cursor at the current time. The static part is drawn once into an offscreen canvas.

const kSeries = [
  {key: 'pitch', label: 'pitch', colour: '#4fc3f7'},
  {key: 'roll', label: 'roll', colour: '#ffb74d'},
  {key: 'stability_margin', label: 'stability margin', colour: '#81c784'},
];
const kDeg = 180 / Math.PI;

function frame(canvas) {
  const s = canvas.width / Math.max(1, canvas.clientWidth || canvas.width);
  return {s, left: 52 * s, right: canvas.width - 12 * s, top: 24 * s, bottom: canvas.height - 24 * s};
}

// a step of 1, 2 or 5 x 10^n giving about `count` intervals over `span`
function niceStep(span, count) {
  const raw = span / Math.max(1, count);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 5]) if (m * p >= raw) return m * p;
  return 10 * p;
}

function valueRange(run) {
  let lo = Infinity, hi = -Infinity;
  for (const {key} of kSeries)
    for (const v of run[key] || []) {
      if (v === null || !Number.isFinite(v)) continue;
      lo = Math.min(lo, v * kDeg);
      hi = Math.max(hi, v * kDeg);
    }
  if (!Number.isFinite(lo)) return [-1, 1];
  if (hi - lo < 1) {
    lo -= 0.5;
    hi += 0.5;
  }
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}

function drawAxes(g, f, duration, lo, hi) {
  g.strokeStyle = '#39414a';
  g.fillStyle = '#aab3bd';
  g.lineWidth = f.s;
  g.font = `${11 * f.s}px system-ui, sans-serif`;
  const x = (t) => f.left + (f.right - f.left) * (duration > 0 ? t / duration : 0);
  const y = (v) => f.bottom - (f.bottom - f.top) * (v - lo) / (hi - lo);
  const dv = niceStep(hi - lo, 4);
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (let v = Math.ceil(lo / dv) * dv; v <= hi; v += dv) {
    g.beginPath();
    g.moveTo(f.left, y(v));
    g.lineTo(f.right, y(v));
    g.stroke();
    g.fillText(`${Number(v.toPrecision(6))}°`, f.left - 6 * f.s, y(v));
  }
  const dt = niceStep(duration > 0 ? duration : 1, 8);
  g.textAlign = 'center';
  g.textBaseline = 'top';
  for (let t = 0; t <= duration + 1e-9; t += dt) g.fillText(`${Number(t.toPrecision(6))} s`, x(t), f.bottom + 5 * f.s);
  g.strokeRect(f.left, f.top, f.right - f.left, f.bottom - f.top);
  return {x, y};
}

function drawSeries(g, f, run, map) {
  const times = run.time || [];
  g.lineWidth = 1.5 * f.s;
  for (const {key, colour} of kSeries) {
    const values = run[key] || [];
    g.strokeStyle = colour;
    g.beginPath();
    let pen = false;
    for (let i = 0; i < times.length && i < values.length; ++i) {
      const v = values[i];
      if (v === null || !Number.isFinite(v)) {
        pen = false;  // a gap where the value is unknown
        continue;
      }
      const px = map.x(times[i]), py = map.y(v * kDeg);
      if (pen) g.lineTo(px, py);
      else g.moveTo(px, py);
      pen = true;
    }
    g.stroke();
  }
}

function drawLegend(g, f) {
  g.font = `${12 * f.s}px system-ui, sans-serif`;
  g.textAlign = 'left';
  g.textBaseline = 'middle';
  let x = f.left;
  for (const {label, colour} of kSeries) {
    g.fillStyle = colour;
    g.fillRect(x, 10 * f.s, 14 * f.s, 3 * f.s);
    g.fillStyle = '#e4e7eb';
    g.fillText(label, x + 19 * f.s, 11 * f.s);
    x += g.measureText(label).width + 40 * f.s;
  }
  g.fillStyle = '#aab3bd';
  g.textAlign = 'right';
  g.fillText('deg', f.right, 11 * f.s);
}

function drawBase(canvas, run, duration) {
  const base = document.createElement('canvas');
  base.width = canvas.width;
  base.height = canvas.height;
  const g = base.getContext('2d');
  const f = frame(canvas);
  const [lo, hi] = valueRange(run);
  const map = drawAxes(g, f, duration, lo, hi);
  drawSeries(g, f, run, map);
  drawLegend(g, f);
  base.map = map;
  return base;
}

// Draws the plot with the cursor at `time`; returns the static part to pass back next time (null: redraw it)
export function drawPlot(canvas, run, duration, time, base) {
  if (!base || base.width !== canvas.width || base.height !== canvas.height) base = drawBase(canvas, run, duration);
  const g = canvas.getContext('2d');
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.drawImage(base, 0, 0);
  const f = frame(canvas);
  const cx = base.map.x(Math.min(Math.max(time, 0), duration));
  g.strokeStyle = '#ffffff';
  g.lineWidth = 1.5 * f.s;
  g.beginPath();
  g.moveTo(cx, f.top);
  g.lineTo(cx, f.bottom);
  g.stroke();
  return base;
}

// The time under a click at `fraction` (0..1) of the plot's width, or null outside the plotted area
export function plotTimeAt(run, duration, fraction, canvas) {
  const c = canvas || document.getElementById('mobmanip-plot');
  const f = frame(c);
  const px = fraction * c.width;
  if (px < f.left || px > f.right || duration <= 0) return null;
  return duration * (px - f.left) / (f.right - f.left);
}
