// The page's query parameters (docs/viewer.md): parsed and checked, in the simulator's coordinates.

// simulator (x forward, y left, z up) -> glTF / three.js (y up): the replay's root turns -90 deg about x
export function toThree(v) {
  return [v[0], v[2], -v[1]];
}

function parseVector(text, name, errors) {
  const parts = text.split(',').map((s) => Number(s));
  if (parts.length !== 3 || parts.some((x) => !Number.isFinite(x))) {
    errors.push(`${name}=${text}: expected x,y,z (three numbers, m)`);
    return null;
  }
  return parts;
}

function parseNumber(text, name, lo, hi, errors) {
  const x = Number(text);
  if (text.trim() === '' || !Number.isFinite(x) || x < lo || x > hi) {
    errors.push(`${name}=${text}: expected a number in [${lo}, ${hi}]`);
    return null;
  }
  return x;
}

function parseSize(text, errors) {
  const m = /^(\d+)x(\d+)$/.exec(text);
  if (!m || Number(m[1]) < 16 || Number(m[2]) < 16 || Number(m[1]) > 8192 || Number(m[2]) > 8192) {
    errors.push(`size=${text}: expected WxH in pixels (16 to 8192)`);
    return null;
  }
  return [Number(m[1]), Number(m[2])];
}

function parseView(q, errors) {
  if (!q.has('eye') && !q.has('target') && !q.has('fov')) return null;
  if (!q.has('eye') || !q.has('target')) {
    errors.push('eye and target: give both');
    return null;
  }
  const eye = parseVector(q.get('eye'), 'eye', errors);
  const target = parseVector(q.get('target'), 'target', errors);
  const fov = q.has('fov') ? parseNumber(q.get('fov'), 'fov', 1, 179, errors) : 50;
  if (!eye || !target || fov === null) return null;
  if (eye.every((x, i) => x === target[i])) {
    errors.push('eye and target: the same point');
    return null;
  }
  return {eye, target, fov};
}

// {t, paused, silhouette, view ({eye, target, fov} or null), size ([w, h] or null), errors}
export function parseOptions(search) {
  const q = new URLSearchParams(search);
  const errors = [];
  const flag = (name) => q.has(name) && q.get(name) !== '0' && q.get(name) !== 'false';
  const t = q.has('t') ? parseNumber(q.get('t'), 't', 0, 1e7, errors) : 0;
  return {
    t: t === null ? 0 : t,
    paused: flag('paused'),
    silhouette: flag('silhouette'),
    view: parseView(q, errors),
    size: q.has('size') ? parseSize(q.get('size'), errors) : null,
    errors,
  };
}
