// The page's elements: the 3D view, the timeline (play / pause, scrub bar, speed, clock) and the plot.

const kStyle = `
body { margin: 0; font: 14px system-ui, sans-serif; background: #1d2126; color: #e4e7eb; }
header { padding: 6px 12px; font-weight: 600; }
#mobmanip-view-box { line-height: 0; }
#mobmanip-view { display: block; touch-action: none; }
.mobmanip-bar { display: flex; align-items: center; gap: 10px; padding: 6px 12px; }
.mobmanip-bar button { width: 64px; }
.mobmanip-bar input[type=range] { flex: 1; }
.mobmanip-clock { font-variant-numeric: tabular-nums; min-width: 120px; text-align: right; }
#mobmanip-plot-box { padding: 0 12px 12px; }
#mobmanip-plot { width: 100%; height: 170px; display: block; background: #101317; }
.mobmanip-error { color: #ff8a80; padding: 12px; }
`;

function element(tag, attributes, parent) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  parent.appendChild(e);
  return e;
}

export function buildPage(run, options) {
  const style = document.createElement('style');
  style.textContent = kStyle;
  document.head.appendChild(style);
  const body = document.body;
  if (!options.size) {
    const header = element('header', {}, body);
    header.textContent = `mobmanip replay: ${run.title || 'run'}`;
  }
  const viewBox = element('div', {id: 'mobmanip-view-box'}, body);
  const view = element('canvas', {id: 'mobmanip-view'}, viewBox);
  const bar = element('div', {class: 'mobmanip-bar'}, body);
  const play = element('button', {id: 'mobmanip-play', type: 'button'}, bar);
  const scrub = element('input', {id: 'mobmanip-scrub', type: 'range', min: '0', max: '0', step: 'any', value: '0',
                                  'aria-label': 'time'}, bar);
  const speed = element('select', {id: 'mobmanip-speed', 'aria-label': 'speed'}, bar);
  for (const s of [0.25, 0.5, 1, 2, 4, 8]) {
    const o = element('option', {value: String(s)}, speed);
    o.textContent = `${s}x`;
    if (s === 1) o.selected = true;
  }
  const clock = element('span', {class: 'mobmanip-clock'}, bar);
  const plotBox = element('div', {id: 'mobmanip-plot-box'}, body);
  const plot = element('canvas', {id: 'mobmanip-plot'}, plotBox);
  if (options.silhouette) {  // the 3D view alone
    bar.style.display = 'none';
    plotBox.style.display = 'none';
  }
  return {view, viewBox, play, scrub, speed, clock, plot, plotBox};
}
