// charts/draw.js — canvas drawing primitives shared by the charts: polylines through scales,
// quadratic and cubic Bézier columns (exact arcs, see arcs.js and hermite.js), arrowheads, dots,
// and the phase planes' markers of the target, the start and a switch.

export function polyline(context, xs, ys, sx, sy, from = 0, to = xs.length - 1) {
  context.beginPath();
  let started = false;
  for (let i = from; i <= to; i += 1) {
    const x = xs[i];
    const y = ys[i];
    if (!Number.isFinite(x) || !Number.isFinite(y)) {
      started = false;
      continue;
    }
    if (started) context.lineTo(sx(x), sy(y));
    else context.moveTo(sx(x), sy(y));
    started = true;
  }
}

/** Quadratic Bézier segments (columns, see arcs.js) as one path, through the scales. */
export function bezier(context, seg, sx, sy, from = 0, to = seg.x0.length - 1) {
  context.beginPath();
  for (let i = from; i <= to; i += 1) {
    if (i === from || seg.x0[i] !== seg.x1[i - 1] || seg.y0[i] !== seg.y1[i - 1]) context.moveTo(sx(seg.x0[i]), sy(seg.y0[i]));
    context.quadraticCurveTo(sx(seg.cx[i]), sy(seg.cy[i]), sx(seg.x1[i]), sy(seg.y1[i]));
  }
}

/** Continues the current path along the segments, without lifting the pen. */
export function bezierOn(context, seg, sx, sy) {
  for (let i = 0; i < seg.x0.length; i += 1) {
    context.lineTo(sx(seg.x0[i]), sy(seg.y0[i]));
    context.quadraticCurveTo(sx(seg.cx[i]), sy(seg.cy[i]), sx(seg.x1[i]), sy(seg.y1[i]));
  }
}

/** Cubic Bézier segments (columns { x0, y0, c1x, c1y, c2x, c2y, x1, y1 }, see hermite.js) as one
 *  path through the scales; a segment that does not start where the last ended lifts the pen. */
export function cubic(context, seg, sx, sy) {
  context.beginPath();
  for (let i = 0; i < seg.x0.length; i += 1) {
    if (i === 0 || seg.x0[i] !== seg.x1[i - 1] || seg.y0[i] !== seg.y1[i - 1]) context.moveTo(sx(seg.x0[i]), sy(seg.y0[i]));
    context.bezierCurveTo(sx(seg.c1x[i]), sy(seg.c1y[i]), sx(seg.c2x[i]), sy(seg.c2y[i]), sx(seg.x1[i]), sy(seg.y1[i]));
  }
}

export function arrowhead(context, x0, y0, x1, y1, size) {
  const angle = Math.atan2(y1 - y0, x1 - x0);
  context.beginPath();
  context.moveTo(x1 + Math.cos(angle) * size * 0.6, y1 + Math.sin(angle) * size * 0.6);
  context.lineTo(x1 - Math.cos(angle - 0.5) * size, y1 - Math.sin(angle - 0.5) * size);
  context.lineTo(x1 - Math.cos(angle + 0.5) * size, y1 - Math.sin(angle + 0.5) * size);
  context.closePath();
  context.fill();
}

export function dot(context, x, y, radius, fill, ring, ringWidth = 2) {
  context.beginPath();
  context.arc(x, y, radius, 0, Math.PI * 2);
  context.fillStyle = fill;
  context.fill();
  if (ring) {
    context.lineWidth = ringWidth;
    context.strokeStyle = ring;
    context.stroke();
  }
}

/** The phase planes' mark of the target: a ring round a dot, in `ink`. */
export function targetMark(context, x, y, ink) {
  context.lineWidth = 2;
  context.strokeStyle = ink;
  context.beginPath();
  context.arc(x, y, 7, 0, Math.PI * 2);
  context.stroke();
  dot(context, x, y, 2.5, ink);
}

/** The phase planes' mark of the start: a ring in `ink` filled with `fill` (the background). */
export function startMark(context, x, y, ink, fill) {
  context.lineWidth = 2.5;
  context.beginPath();
  context.arc(x, y, 6, 0, Math.PI * 2);
  context.fillStyle = fill;
  context.fill();
  context.strokeStyle = ink;
  context.stroke();
}

/** The phase planes' mark of a switch: a diamond `radius` from its centre to each corner, in
 *  `ink`, rimmed in `rim` (the background). */
export function switchMark(context, x, y, radius, ink, rim) {
  context.beginPath();
  context.moveTo(x, y - radius);
  context.lineTo(x + radius, y);
  context.lineTo(x, y + radius);
  context.lineTo(x - radius, y);
  context.closePath();
  context.fillStyle = ink;
  context.fill();
  context.lineWidth = 1.5;
  context.strokeStyle = rim;
  context.stroke();
}
