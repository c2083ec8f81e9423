// charts/scale.js — scales and ticks: the linear map from data to pixels, the data's extent and
// padding, and round tick values. Pure (no DOM), shared by every chart of every model.

/** Round numbers for axis ticks: steps of 1, 2 or 5 times a power of ten, about `count` of them.
 *  With `least`, a finer step is taken until at least that many ticks fall in range, so that a
 *  short chart still shows a value either side of 0. */
export function niceTicks(min, max, count, least = 0) {
  const span = max - min;
  if (!(span > 0) || !Number.isFinite(span)) return { step: 1, values: [min] };
  const raw = span / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  const fraction = raw / power;
  const steps = [0.5, 1, 2, 5, 10].map((m) => m * power);
  let index = fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 3 : 4;
  const at = (step) => {
    const values = [];
    for (let k = Math.ceil(min / step - 1e-9); k * step <= max + step * 1e-9; k += 1) {
      values.push(Math.abs(k * step) < step * 1e-9 ? 0 : k * step);
    }
    return { step, values };
  };
  let ticks = at(steps[index]);
  while (ticks.values.length < least && index > 0) ticks = at(steps[--index]);
  return ticks;
}

export function extent(arrays, initial = [Infinity, -Infinity]) {
  let [lo, hi] = initial;
  for (const array of arrays) {
    if (!array) continue;
    for (const value of array) {
      if (Number.isFinite(value)) {
        if (value < lo) lo = value;
        if (value > hi) hi = value;
      }
    }
  }
  return [lo, hi];
}

/** [lo, hi] widened by `fraction` of its span on each side; a point or an empty extent gets a
 *  span of its own, so that a chart never divides by zero. */
export function pad([lo, hi], fraction, fallback = 1) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [-fallback, fallback];
  const span = hi - lo;
  if (span <= Math.max(Math.abs(lo), Math.abs(hi)) * 1e-12 || span === 0) {
    const half = Math.max(Math.abs(lo), fallback) * 0.5 || fallback;
    return [lo - half, hi + half];
  }
  return [lo - span * fraction, hi + span * fraction];
}

/** A linear map from data to CSS pixels inside the plot rectangle. */
export function scale(domain, range) {
  const [d0, d1] = domain;
  const [r0, r1] = range;
  const k = (r1 - r0) / (d1 - d0);
  const map = (value) => r0 + (value - d0) * k;
  map.domain = domain;
  map.range = range;
  return map;
}
