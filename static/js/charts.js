// charts.js — the three Canvas 2D charts: the phase plane (data-chart="phase"), position and
// velocity over time ("state") and the control over time ("control"). Part of the module map in
// api.js.
//
// Why Canvas 2D of our own: no dependency, a few kilobytes, and full control of the phase plane
// (shaded regions bounded by the switching curve, arcs coloured by their control, markers).
// Every number drawn comes from an API answer; the charts only map data to pixels. The ideal
// case comes as columns (see arcs.js): its path as arcs, drawn exactly as quadratic Bézier
// segments, the marker integrated exactly on its arc, and the switching curve as segments.
//
// ChartSet.setIdeal({ path, curve, start, target, switches, controls, t_final }):
//   path      arcs as columns { t, x, v, u } (arcs.js)
//   curve     the switching curve as phase-plane segments { x0, y0, cx, cy, x1, y1 }, from the
//             bottom of the view to the top, or null
//   start     [x, v], or null when the start is the target; target [x, v]
//   switches  [{ t, x, v }], the switch instants and states
//   controls  [u_lo, u_hi], the control bounds; t_final the end of the path
//   limits    [v_min, v_max], the velocity limits, or null
//
// Each chart paints its static content (grid, axes, curves) into an off-screen cache when the data,
// size or palette changes, and per animation frame only copies the cache and draws the cursor, so
// animation costs almost nothing. Canvases are sized to device pixels (devicePixelContentBoxSize)
// for crisp lines on high-DPI screens, and colours come from CSS custom properties.
//
// Overlays: ChartSet.setOverlays([{ label, t, x, v, u, colour: "--c-overlay" }]) draws extra
// trajectories over the ideal one on all three charts, with their own moving cursor: a dashed
// path on the phase plane, x dotted (in its own colour, "--c-overlay-x" unless colourX says
// otherwise) and v dash-dotted over time, u as a thin step line (fine enough to show a control
// that flips every sample). Every field but t is optional, so a closed-loop simulation can be
// compared with the ideal solution.

import { bounds, phaseSegments, pointOn, positionSegments, stateAt, velocitySegments } from "./arcs.js";
import { MINUS, fixed3, signedControl, tick } from "./format.js";

const PALETTE_KEYS = [
  "chart-bg", "chart-grid", "chart-axis", "chart-text", "chart-title", "c-minus", "c-plus",
  "region-minus", "region-plus", "c-curve", "c-x", "c-v", "c-switch", "c-marker-ring", "c-overlay",
  "c-overlay-x",
];

/** The chart colours and font, read from the CSS custom properties of the page. */
export function readPalette() {
  const root = getComputedStyle(document.documentElement);
  const palette = {};
  for (const key of PALETTE_KEYS) palette[key] = root.getPropertyValue(`--${key}`).trim() || "#888";
  palette.font = getComputedStyle(document.body).fontFamily || "system-ui, sans-serif";
  return palette;
}

/** Round numbers for axis ticks: steps of 1, 2 or 5 times a power of ten. */
export function niceTicks(min, max, count) {
  const span = max - min;
  if (!(span > 0) || !Number.isFinite(span)) return { step: 1, values: [min] };
  const raw = span / Math.max(1, count);
  const power = 10 ** Math.floor(Math.log10(raw));
  const fraction = raw / power;
  const step = (fraction < 1.5 ? 1 : fraction < 3.5 ? 2 : fraction < 7.5 ? 5 : 10) * power;
  const values = [];
  for (let k = Math.ceil(min / step - 1e-9); k * step <= max + step * 1e-9; k += 1) {
    values.push(Math.abs(k * step) < step * 1e-9 ? 0 : k * step);
  }
  return { step, values };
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

function pad([lo, hi], fraction, fallback = 1) {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return [-fallback, fallback];
  const span = hi - lo;
  if (span <= Math.max(Math.abs(lo), Math.abs(hi)) * 1e-12 || span === 0) {
    const half = Math.max(Math.abs(lo), fallback) * 0.5 || fallback;
    return [lo - half, hi + half];
  }
  return [lo - span * fraction, hi + span * fraction];
}

/** Index i with t[i] <= time < t[i+1] (clamped), by bisection: samples are ascending in t. */
function bracket(t, time) {
  let lo = 0;
  let hi = t.length - 1;
  if (hi <= 0 || time <= t[0]) return 0;
  if (time >= t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Linear interpolation of a sampled series at `time` (drawing only: the samples are exact). */
export function interpolate(t, series, time) {
  if (!t || !series || t.length === 0) return NaN;
  const i = bracket(t, time);
  if (i >= t.length - 1) return series[t.length - 1];
  const span = t[i + 1] - t[i];
  const fraction = span > 0 ? Math.min(1, Math.max(0, (time - t[i]) / span)) : 0;
  return series[i] + (series[i + 1] - series[i]) * fraction;
}

/** The control in force at `time`: u[i] applies from t[i] on (a step, not interpolated). */
export function stepAt(t, u, time) {
  if (!t || !u || t.length === 0) return NaN;
  return u[bracket(t, time)];
}

function overlayColour(palette, overlay, key = "colour", fallback = "--c-overlay") {
  return palette[(overlay[key] || fallback).replace(/^--/, "")] || palette[fallback.slice(2)];
}

function controlColour(palette, u) {
  if (u < 0) return palette["c-minus"];
  if (u > 0) return palette["c-plus"];
  return palette["c-curve"];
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

/** Common machinery: device-pixel sizing, cached static layer, per-frame cursor. */
export class CanvasChart {
  constructor(canvas) {
    this.canvas = canvas;
    this.context = canvas.getContext("2d");
    this.cache = document.createElement("canvas");
    this.cacheContext = this.cache.getContext("2d");
    this.width = 0;
    this.height = 0;
    this.ratio = 1;
    this.ideal = null;
    this.overlays = [];
    this.palette = null;
    this.time = 0;
    this.stale = true;
  }

  resize(cssWidth, cssHeight, deviceWidth, deviceHeight) {
    // Hidden (the phone's glance on a wide screen): nothing to paint until it shows again.
    if (cssWidth <= 0 || cssHeight <= 0) {
      this.width = 0;
      return;
    }
    this.width = cssWidth;
    this.height = cssHeight;
    this.ratio = deviceWidth / cssWidth;
    for (const canvas of [this.canvas, this.cache]) {
      canvas.width = deviceWidth;
      canvas.height = deviceHeight;
    }
    this.stale = true;
  }

  setIdeal(ideal) {
    this.ideal = ideal;
    this.stale = true;
  }

  setOverlays(overlays) {
    this.overlays = overlays;
    this.stale = true;
  }

  setPalette(palette) {
    this.palette = palette;
    this.stale = true;
  }

  /** Paint the chart for animation time `time` (seconds); repaints the cache only if needed. */
  render(time) {
    this.time = time;
    if (!this.palette || this.width === 0) return false;
    const repainted = this.stale;
    if (this.stale) {
      const context = this.cacheContext;
      context.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
      context.clearRect(0, 0, this.width, this.height);
      context.fillStyle = this.palette["chart-bg"];
      context.fillRect(0, 0, this.width, this.height);
      this.layout();
      if (this.ideal) this.paintStatic(context);
      else this.paintEmpty(context);
      this.stale = false;
    }
    const context = this.context;
    context.setTransform(1, 0, 0, 1, 0, 0);
    context.clearRect(0, 0, this.canvas.width, this.canvas.height);
    context.drawImage(this.cache, 0, 0);
    if (this.ideal) {
      context.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
      this.paintCursor(context, time);
    }
    return repainted;
  }

  get compact() {
    return this.width < 480;
  }

  /** Plot rectangle in CSS pixels. */
  frame() {
    const left = this.compact ? 50 : 62;
    const bottom = this.compact ? 40 : 44;
    return { left, top: 14, right: this.width - 14, bottom: this.height - bottom };
  }

  font(size, weight = 400) {
    return `${weight} ${size}px ${this.palette.font}`;
  }

  paintEmpty(context) {
    context.fillStyle = this.palette["chart-text"];
    context.font = this.font(13);
    context.textAlign = "center";
    context.textBaseline = "middle";
    context.fillText("Waiting for a valid case…", this.width / 2, this.height / 2);
  }

  /** Grid, tick labels and axis titles. */
  paintAxes(context, sx, sy, xTicks, yTicks, xTitle, yTitle, yLabel = (value) => tick(value, yTicks.step)) {
    const f = this.frame();
    const p = this.palette;
    context.save();
    context.lineWidth = 1;
    context.strokeStyle = p["chart-grid"];
    context.beginPath();
    for (const value of xTicks.values) {
      const x = Math.round(sx(value)) + 0.5;
      context.moveTo(x, f.top);
      context.lineTo(x, f.bottom);
    }
    for (const value of yTicks.values) {
      const y = Math.round(sy(value)) + 0.5;
      context.moveTo(f.left, y);
      context.lineTo(f.right, y);
    }
    context.stroke();

    context.strokeStyle = p["chart-axis"];
    context.strokeRect(f.left + 0.5, f.top + 0.5, f.right - f.left - 1, f.bottom - f.top - 1);

    context.fillStyle = p["chart-text"];
    context.font = this.font(this.compact ? 11 : 12);
    context.textAlign = "center";
    context.textBaseline = "top";
    let lastRight = -Infinity;
    for (const value of xTicks.values) {
      const x = sx(value);
      const text = tick(value, xTicks.step);
      const half = context.measureText(text).width / 2;
      if (x - half < lastRight + 6) continue;
      context.fillText(text, x, f.bottom + 6);
      lastRight = x + half;
    }
    context.textAlign = "right";
    context.textBaseline = "middle";
    for (const value of yTicks.values) context.fillText(yLabel(value), f.left - 7, sy(value));

    context.fillStyle = p["chart-title"];
    context.font = this.font(this.compact ? 11 : 12, 600);
    context.textAlign = "center";
    context.textBaseline = "bottom";
    context.fillText(xTitle, (f.left + f.right) / 2, this.height - 4);
    context.translate(14, (f.top + f.bottom) / 2);
    context.rotate(-Math.PI / 2);
    context.textBaseline = "middle";
    context.fillText(yTitle, 0, 0);
    context.restore();
  }

  clipToFrame(context) {
    const f = this.frame();
    context.beginPath();
    context.rect(f.left, f.top, f.right - f.left, f.bottom - f.top);
    context.clip();
  }

  /** Text with a halo in the background colour, so it reads over lines and shading. */
  label(context, text, x, y, colour, align = "left", baseline = "bottom", weight = 600) {
    const f = this.frame();
    context.save();
    context.font = this.font(this.compact ? 11 : 12, weight);
    const width = context.measureText(text).width;
    let left = align === "left" ? x : align === "right" ? x - width : x - width / 2;
    left = Math.min(Math.max(left, f.left + 3), f.right - width - 3);
    let top = baseline === "bottom" ? y - 12 : baseline === "top" ? y : y - 6;
    top = Math.min(Math.max(top, f.top + 2), f.bottom - 14);
    context.textAlign = "left";
    context.textBaseline = "top";
    context.lineJoin = "round";
    context.lineWidth = 4;
    context.strokeStyle = this.palette["chart-bg"];
    context.strokeText(text, left, top);
    context.fillStyle = colour;
    context.fillText(text, left, top);
    context.restore();
  }
}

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
function bezier(context, seg, sx, sy, from = 0, to = seg.x0.length - 1) {
  context.beginPath();
  for (let i = from; i <= to; i += 1) {
    if (i === from || seg.x0[i] !== seg.x1[i - 1] || seg.y0[i] !== seg.y1[i - 1]) context.moveTo(sx(seg.x0[i]), sy(seg.y0[i]));
    context.quadraticCurveTo(sx(seg.cx[i]), sy(seg.cy[i]), sx(seg.x1[i]), sy(seg.y1[i]));
  }
}

/** Continues the current path along the segments, without lifting the pen. */
function bezierOn(context, seg, sx, sy) {
  for (let i = 0; i < seg.x0.length; i += 1) {
    context.lineTo(sx(seg.x0[i]), sy(seg.y0[i]));
    context.quadraticCurveTo(sx(seg.cx[i]), sy(seg.cy[i]), sx(seg.x1[i]), sy(seg.y1[i]));
  }
}

function arrowhead(context, x0, y0, x1, y1, size) {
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

/** A positive number to two significant digits, for the inset's extent: "0.35", "1.2", "40". */
function twoDigits(value) {
  return String(Number(value.toPrecision(2))).replace("-", MINUS);
}

/** How much the phase plane's inset magnifies the neighbourhood of the origin. */
const INSET_ZOOM = 20;

/** The arcs of the ideal path in the phase plane, each in the colour of its control, with an
 *  arrow at its middle showing the direction of motion. */
function paintArcs(context, palette, seg, sx, sy, width, arrows) {
  context.lineWidth = width;
  context.lineCap = "round";
  context.lineJoin = "round";
  for (let i = 0; i < seg.x0.length; i += 1) {
    const colour = controlColour(palette, seg.u[i]);
    context.strokeStyle = colour;
    bezier(context, seg, sx, sy, i, i);
    context.stroke();
    if (!arrows) continue;
    const mid = pointOn(seg, i, 0.5);
    const dx = sx(mid.x + mid.dx) - sx(mid.x);
    const dy = sy(mid.y + mid.dy) - sy(mid.y);
    const length = Math.hypot(dx, dy);
    if (!(length > 0)) continue;
    context.fillStyle = colour;
    const [px, py] = [sx(mid.x), sy(mid.y)];
    arrowhead(context, px - dx / length, py - dy / length, px, py, 9);
  }
}

/** Phase plane: x across, v up, switching curve, shaded regions, arcs, markers, moving state. */
export class PhasePlaneChart extends CanvasChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const { path, curve, target } = this.ideal;
    this.arcs = phaseSegments(path);
    const arcBox = bounds(this.arcs);
    const curveBox = curve ? bounds(curve) : { x: [Infinity, -Infinity], y: [Infinity, -Infinity] };
    const overlayV = extent(this.overlays.map((o) => o.v));
    const limits = this.ideal.limits || [];
    const allV = extent([[curveBox.y[0], curveBox.y[1], overlayV[0], overlayV[1], ...arcBox.y, ...path.v, target[1], ...limits]]);
    // The view spans the switching curve's v range exactly, so both branches run from the bottom
    // edge to the top edge and the shaded regions are bounded by the curve alone. Only if the curve
    // does not cover everything to draw (or is degenerate) does the view get padding.
    const curveV = curveBox.y;
    const curveCovers = curveV[1] - curveV[0] > 1e-12 && curveV[0] <= allV[0] && curveV[1] >= allV[1];
    // With a velocity limit the curve ends in coast lines at the limits: padded, so that a coast
    // (and a start on it) is not drawn on the frame.
    const vRange = curveCovers && limits.length === 0 ? curveV : pad(allV, 0.12);
    const xRange = pad(extent([arcBox.x, curveBox.x, path.x, ...this.overlays.map((o) => o.x), [0, target[0]]]), 0.07);
    // While a marker is dragged the view holds still (ChartSet.freezeView), so the plane does
    // not slide under the pointer.
    const view = this.frozenView || { x: xRange, v: vRange };
    this.sx = scale(view.x, [f.left, f.right]);
    this.sy = scale(view.v, [f.bottom, f.top]);
  }

  /** Shades the two sides of the switching curve: right of and above it the control is the
   *  lower bound, left of and below it the upper one. The curve runs from its lower end to its
   *  upper end; an end that is a coast line (horizontal, at a velocity limit) goes on to the
   *  side it comes from, an end of a half-parabola to the edge above or below. */
  paintRegions(context, sx, sy, top, bottom, left, right) {
    const p = this.palette;
    const { curve } = this.ideal;
    if (!curve || curve.x0.length === 0) return;
    const n = curve.x0.length;
    const flat = (i) => curve.y0[i] === curve.y1[i];
    const start = flat(0) ? [curve.x0[0] > curve.x1[0] ? right : left, sy(curve.y0[0])] : [sx(curve.x0[0]), bottom];
    const end = flat(n - 1) ? [curve.x1[n - 1] > curve.x0[n - 1] ? right : left, sy(curve.y1[n - 1])] : [sx(curve.x1[n - 1]), top];
    const region = (side, fill) => {
      context.beginPath();
      context.moveTo(start[0], start[1]);
      bezierOn(context, curve, sx, sy);
      context.lineTo(end[0], end[1]);
      context.lineTo(end[0], top);
      context.lineTo(side, top);
      context.lineTo(side, bottom);
      context.lineTo(start[0], bottom);
      context.closePath();
      context.fillStyle = fill;
      context.fill();
    };
    // Beyond a velocity limit the state is first braked back to it, whichever side of the curve
    // it is on: the lower bound above v_max, the upper one below v_min. The two regions are
    // clipped to between the limits and the bands beyond them take those colours.
    const limits = this.ideal.limits;
    const [high, low] = limits && limits.length === 2 ? [sy(limits[1]), sy(limits[0])] : [top, bottom];
    context.save();
    context.beginPath();
    context.rect(left, Math.max(top, high), right - left, Math.min(bottom, low) - Math.max(top, high));
    context.clip();
    region(right, p["region-minus"]);
    region(left, p["region-plus"]);
    context.restore();
    const band = (from, to, fill) => {
      if (to <= from) return;
      context.fillStyle = fill;
      context.fillRect(left, from, right - left, to - from);
    };
    band(top, Math.min(bottom, high), p["region-minus"]);
    band(Math.max(top, low), bottom, p["region-plus"]);
  }

  /** The velocity limits, as thin lines across the plot with their names. */
  paintLimits(context) {
    const { limits } = this.ideal;
    if (!limits) return;
    const p = this.palette;
    const f = this.frame();
    context.save();
    context.strokeStyle = p["c-switch"];
    context.lineWidth = 1.25;
    context.setLineDash([1.5, 3.5]);
    for (const [value, name] of [[limits[1], "v_max"], [limits[0], "v_min"]]) {
      const y = Math.round(this.sy(value)) + 0.5;
      if (y < f.top || y > f.bottom) continue;
      context.beginPath();
      context.moveTo(f.left, y);
      context.lineTo(f.right, y);
      context.stroke();
      this.label(context, `${name} ${fixed3(value)}`, f.left + 8, name === "v_max" ? y - 3 : y + 3, p["chart-text"], "left", name === "v_max" ? "bottom" : "top", 500);
    }
    context.restore();
  }

  paintStatic(context) {
    const p = this.palette;
    const f = this.frame();
    const { sx, sy } = this;
    const { curve, start, target, switches, controls } = this.ideal;
    const xTicks = niceTicks(sx.domain[0], sx.domain[1], Math.max(3, Math.floor((f.right - f.left) / 80)));
    const yTicks = niceTicks(sy.domain[0], sy.domain[1], Math.max(3, Math.floor((f.bottom - f.top) / 48)));

    context.save();
    this.clipToFrame(context);
    // An underlay (the time-to-go field, field.js) shades the plane in place of the two regions.
    if (this.underlay) this.underlay.paint(context, this);
    else this.paintRegions(context, sx, sy, f.top - 50, f.bottom + 50, f.left - 50, f.right + 50);
    context.restore();

    this.paintAxes(context, sx, sy, xTicks, yTicks, "position x (m)", "velocity v (m/s)");

    context.save();
    this.clipToFrame(context);
    context.strokeStyle = p["chart-axis"];
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(Math.round(sx(0)) + 0.5, f.top);
    context.lineTo(Math.round(sx(0)) + 0.5, f.bottom);
    context.moveTo(f.left, Math.round(sy(0)) + 0.5);
    context.lineTo(f.right, Math.round(sy(0)) + 0.5);
    context.stroke();

    if (curve) {
      context.setLineDash([7, 5]);
      context.lineWidth = 1.75;
      context.strokeStyle = p["c-curve"];
      bezier(context, curve, sx, sy);
      context.stroke();
      context.setLineDash([]);
    }

    this.paintLimits(context);
    paintArcs(context, p, this.arcs, sx, sy, 3, true);

    // Overlays go on top: dashed, so the ideal arc shows through the gaps where they coincide.
    for (const overlay of this.overlays) {
      if (!overlay.x || !overlay.v) continue;
      context.setLineDash([6, 4]);
      context.lineWidth = 2.5;
      context.lineCap = "butt";
      context.strokeStyle = overlayColour(p, overlay);
      polyline(context, overlay.x, overlay.v, sx, sy);
      context.stroke();
      context.setLineDash([]);
    }
    context.restore();

    // Markers: the target, the start, the switch points.
    const ink = p["c-curve"];
    const ox = sx(target[0]);
    const oy = sy(target[1]);
    context.lineWidth = 2;
    context.strokeStyle = ink;
    context.beginPath();
    context.arc(ox, oy, 7, 0, Math.PI * 2);
    context.stroke();
    dot(context, ox, oy, 2.5, ink);
    const atOrigin = target[0] === 0 && target[1] === 0;
    this.label(context, atOrigin ? "origin" : "target", ox + 10, oy + 4, p["chart-title"], "left", "top");

    if (start) {
      const startX = sx(start[0]);
      const startY = sy(start[1]);
      context.lineWidth = 2.5;
      context.beginPath();
      context.arc(startX, startY, 6, 0, Math.PI * 2);
      context.fillStyle = p["chart-bg"];
      context.fill();
      context.strokeStyle = ink;
      context.stroke();
      this.label(context, "start", startX + 10, startY - 6, p["chart-title"]);
    }

    // A switch's label that would run into the previous one (two switches close together, as
    // at the ends of a short coast on a phone) is left out; the diamonds still mark both.
    context.save();
    context.font = this.font(this.compact ? 11 : 12, 600);
    const switchLabelWidth = context.measureText("switch").width;
    context.restore();
    const switchLabels = [];
    for (const point of switches) {
      const switchX = sx(point.x);
      const switchY = sy(point.v);
      context.beginPath();
      context.moveTo(switchX, switchY - 7);
      context.lineTo(switchX + 7, switchY);
      context.lineTo(switchX, switchY + 7);
      context.lineTo(switchX - 7, switchY);
      context.closePath();
      context.fillStyle = ink;
      context.fill();
      context.lineWidth = 1.5;
      context.strokeStyle = p["chart-bg"];
      context.stroke();
      const toRight = switchX < (f.left + f.right) / 2;
      const box = toRight ? [switchX + 9, switchY - 8, switchX + 13 + switchLabelWidth, switchY + 8] : [switchX - 13 - switchLabelWidth, switchY - 8, switchX - 9, switchY + 8];
      const meets = switchLabels.some(([l, t, r, b]) => box[0] < r + 4 && box[2] > l - 4 && box[1] < b && box[3] > t);
      if (meets) continue;
      switchLabels.push(box);
      this.label(context, "switch", switchX + (toRight ? 11 : -11), switchY, p["chart-title"], toRight ? "left" : "right", "middle");
    }

    // Region names, in the corners that always lie on their side of the curve; a name that
    // would cover a marker or its label (the start, a switch, the target) is left out (the
    // legend names the regions).
    context.save();
    context.font = this.font(this.compact ? 11 : 12, 600);
    const taken = [];
    const labelWidth = (text) => context.measureText(text).width;
    if (start) {
      const [startX, startY] = [sx(start[0]), sy(start[1])];
      taken.push([startX - 10, startY - 20, startX + 14 + labelWidth("start"), startY + 10]);
    }
    for (const point of switches) {
      const [switchX, switchY] = [sx(point.x), sy(point.v)];
      const toRight = switchX < (f.left + f.right) / 2;
      const width = 11 + labelWidth("switch");
      taken.push(toRight ? [switchX - 8, switchY - 9, switchX + width + 4, switchY + 9] : [switchX - width - 4, switchY - 9, switchX + 8, switchY + 9]);
    }
    taken.push([ox - 9, oy - 9, ox + 14 + labelWidth("target"), oy + 20]);
    // The velocity limits' names, at the left end of their lines (paintLimits).
    for (const [value, above] of (this.ideal.limits || []).map((v, i) => [v, i === 1])) {
      const y = sy(value);
      taken.push([f.left + 4, above ? y - 18 : y, f.left + 12 + labelWidth("v_max −00.000"), above ? y : y + 18]);
    }
    const clear = (text, left, top) => {
      const [right, bottom] = [left + labelWidth(text), top + 14];
      return taken.every(([l, t, r, b]) => left > r || right < l || top > b || bottom < t);
    };
    const upper = `u = ${signedControl(controls[0])}`;
    const lower = `u = ${signedControl(controls[1])}`;
    const upperWidth = context.measureText(upper).width;
    const upperClear = clear(upper, f.right - 8 - upperWidth, f.top + 6);
    const lowerClear = clear(lower, f.left + 8, f.bottom - 20);
    context.restore();
    if (upperClear) this.label(context, upper, f.right - 8, f.top + 6, p["c-minus"], "right", "top");
    if (lowerClear) this.label(context, lower, f.left + 8, f.bottom - 6, p["c-plus"], "left", "bottom");

    this.inset = this.insetLayout();
    if (this.inset) this.paintInset(context, this.inset);
  }

  /**
   * With an overlay that comes near the target, a view of it magnified INSET_ZOOM times, where a
   * sampled law chatters and a boundary layer or a hand-over makes its difference. It sits in the
   * corner the ideal path never visits: lower left when the path lies right of the target (a
   * start above the curve stays right of or above it), upper right in the mirror case. Same shape
   * as the plot, so x and v are magnified alike.
   */
  insetLayout() {
    if (!this.overlays.some((o) => o.x && o.v)) return null;
    const f = this.frame();
    const plotW = f.right - f.left;
    const plotH = f.bottom - f.top;
    const [tx, tv] = this.ideal.target;
    const box = bounds(this.arcs);
    const lowerLeft = !(box.x[0] < tx) || (box.x[0] + box.x[1]) / 2 >= tx;
    // It must stay inside its quadrant, clear of the target and of the region name below it.
    const roomX = lowerLeft ? this.sx(tx) - f.left - 14 : f.right - this.sx(tx) - 14;
    const roomY = lowerLeft ? f.bottom - this.sy(tv) - 34 : this.sy(tv) - f.top - 34;
    const width = Math.round(Math.min(260, plotW * 0.34, roomX, (roomY * plotW) / plotH));
    if (!(width >= 80)) return null;
    const height = Math.round((width * plotH) / plotW);
    const left = lowerLeft ? f.left + 10 : f.right - 10 - width;
    const top = lowerLeft ? f.bottom - 30 - height : f.top + 30;
    const halfX = (width * (this.sx.domain[1] - this.sx.domain[0])) / (2 * INSET_ZOOM * plotW);
    const halfV = (height * (this.sy.domain[1] - this.sy.domain[0])) / (2 * INSET_ZOOM * plotH);
    // Nothing to magnify if no overlay comes near the target (an open-loop miss, say).
    const near = (o) => o.x && o.v && o.x.some((value, i) => Math.abs(value - tx) <= halfX && Math.abs(o.v[i] - tv) <= halfV);
    if (!this.overlays.some(near)) return null;
    return {
      left, top, width, height, halfX, halfV, tx, tv,
      zx: scale([tx - halfX, tx + halfX], [left, left + width]),
      zy: scale([tv - halfV, tv + halfV], [top + height, top]),
    };
  }

  paintInset(context, inset) {
    const p = this.palette;
    const { left, top, width, height, zx, zy, tx, tv } = inset;
    const { curve } = this.ideal;

    // Where the inset looks, marked on the main plot.
    context.save();
    context.strokeStyle = p["chart-title"];
    context.globalAlpha = 0.7;
    context.lineWidth = 1;
    context.strokeRect(Math.round(this.sx(tx - inset.halfX)) + 0.5, Math.round(this.sy(tv + inset.halfV)) + 0.5,
      Math.round(this.sx(tx + inset.halfX) - this.sx(tx - inset.halfX)), Math.round(this.sy(tv - inset.halfV) - this.sy(tv + inset.halfV)));
    context.restore();

    context.save();
    context.fillStyle = p["chart-bg"];
    context.fillRect(left, top, width, height);
    context.beginPath();
    context.rect(left, top, width, height);
    context.clip();
    this.paintRegions(context, zx, zy, top - 50, top + height + 50, left - 50, left + width + 50);
    context.strokeStyle = p["chart-axis"];
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(Math.round(zx(tx)) + 0.5, top);
    context.lineTo(Math.round(zx(tx)) + 0.5, top + height);
    context.moveTo(left, Math.round(zy(tv)) + 0.5);
    context.lineTo(left + width, Math.round(zy(tv)) + 0.5);
    context.stroke();
    if (curve) {
      context.setLineDash([7, 5]);
      context.lineWidth = 1.5;
      context.strokeStyle = p["c-curve"];
      bezier(context, curve, zx, zy);
      context.stroke();
      context.setLineDash([]);
    }
    paintArcs(context, p, this.arcs, zx, zy, 3, false);
    for (const overlay of this.overlays) {
      if (!overlay.x || !overlay.v) continue;
      context.setLineDash([6, 4]);
      context.lineWidth = 2;
      context.lineCap = "butt";
      context.strokeStyle = overlayColour(p, overlay);
      polyline(context, overlay.x, overlay.v, zx, zy);
      context.stroke();
      context.setLineDash([]);
    }
    context.lineWidth = 1.5;
    context.strokeStyle = p["c-curve"];
    context.beginPath();
    context.arc(zx(tx), zy(tv), 5, 0, Math.PI * 2);
    context.stroke();
    context.restore();

    context.strokeStyle = p["chart-axis"];
    context.lineWidth = 1;
    context.strokeRect(left + 0.5, top + 0.5, width - 1, height - 1);
  }

  /** The inset's title and extent, drawn with the moving markers (after them), so that no
   *  marker passing by covers them. */
  paintInsetText(context, inset) {
    const p = this.palette;
    const { left, top, width, height } = inset;
    context.save();
    context.font = this.font(this.compact ? 10 : 11, 600);
    context.textAlign = "left";
    context.textBaseline = "top";
    context.lineJoin = "round";
    context.lineWidth = 4;
    context.strokeStyle = p["chart-bg"];
    const fits = (text) => context.measureText(text).width <= width - 12;
    const atOrigin = inset.tx === 0 && inset.tv === 0;
    const long = `around the ${atOrigin ? "origin" : "target"}, ×${INSET_ZOOM}`;
    const title = fits(long) ? long : `${atOrigin ? "origin" : "target"} ×${INSET_ZOOM}`;
    // Its extent: the inset spans ±halfX across and ±halfV up around the target.
    const spanX = `x ±${twoDigits(inset.halfX)} m`;
    const spanV = `v ±${twoDigits(inset.halfV)} m/s`;
    const lines = [title, ...(fits(`${spanX}, ${spanV}`) ? [`${spanX}, ${spanV}`] : [spanX, spanV])];
    const lineHeight = this.compact ? 12 : 13;
    lines.forEach((text, k) => {
      const y = k === 0 ? top + 5 : top + height - 5 - (lines.length - k) * lineHeight;
      context.strokeText(text, left + 6, y);
      context.fillStyle = k === 0 ? p["chart-title"] : p["chart-text"];
      context.fillText(text, left + 6, y);
    });
    context.restore();
  }

  paintCursor(context, time) {
    const p = this.palette;
    const state = stateAt(this.ideal.path, time);
    const px = this.sx(state.x);
    const py = this.sy(state.v);
    const colour = controlColour(p, state.u);
    if (Number.isFinite(px) && Number.isFinite(py)) {
      context.save();
      context.globalAlpha = 0.22;
      dot(context, px, py, 13, colour);
      context.restore();
      dot(context, px, py, 7, colour, p["c-marker-ring"], 2.5);
    }
    // The overlay's marker last, so it stays visible while it runs on top of the ideal one.
    const inset = this.inset;
    const inInset = (a, b) => inset && Math.abs(a - inset.tx) <= inset.halfX && Math.abs(b - inset.tv) <= inset.halfV;
    if (inInset(state.x, state.v)) dot(context, inset.zx(state.x), inset.zy(state.v), 4.5, colour, p["c-marker-ring"], 1.5);
    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.x || !overlay.v) continue;
      const ox = interpolate(overlay.t, overlay.x, time);
      const ov = interpolate(overlay.t, overlay.v, time);
      if (!Number.isFinite(ox) || !Number.isFinite(ov)) continue;
      dot(context, this.sx(ox), this.sy(ov), 5.5, overlayColour(p, overlay), p["c-marker-ring"], 2);
      if (inInset(ox, ov)) dot(context, inset.zx(ox), inset.zy(ov), 4.5, overlayColour(p, overlay), p["c-marker-ring"], 1.5);
    }
    if (inset) this.paintInsetText(context, inset);
  }
}

/** Shared time axis for the two time charts, so their cursors line up. */
function timeDomain(ideal, overlays) {
  let end = ideal.t_final;
  for (const overlay of overlays) {
    if (overlay.t && overlay.t.length) end = Math.max(end, overlay.t[overlay.t.length - 1]);
  }
  return end > 0 && Number.isFinite(end) ? [0, end * 1.04] : [0, 1];
}

class TimeChart extends CanvasChart {
  /** A strip above the plot holds the switch label, where no curve or level line can cross it. */
  frame() {
    return { ...super.frame(), top: this.compact ? 22 : 24 };
  }

  /** A dotted line at each switch instant, labelled where the label fits. */
  paintTimeMarks(context) {
    const p = this.palette;
    const f = this.frame();
    context.save();
    context.font = this.font(this.compact ? 11 : 12, 600);
    let lastRight = -Infinity;
    for (const { t } of this.ideal.switches) {
      context.strokeStyle = p["c-switch"];
      context.lineWidth = 1.5;
      context.setLineDash([2, 4]);
      const xs = Math.round(this.sx(t)) + 0.5;
      context.beginPath();
      context.moveTo(xs, f.top - 5);
      context.lineTo(xs, f.bottom);
      context.stroke();
      const text = `switch ${fixed3(t)} s`;
      const width = context.measureText(text).width;
      // Right of the line if it fits, else left of it; never beyond the chart nor over another.
      const left = xs + 5 + width <= this.width - 4 ? xs + 5 : Math.max(4, xs - 5 - width);
      if (left < lastRight + 8) continue;
      lastRight = left + width;
      context.fillStyle = p["chart-title"];
      context.textAlign = "left";
      context.textBaseline = "alphabetic";
      context.fillText(text, left, f.top - 6);
    }
    context.restore();
  }

  paintTimeCursor(context, time) {
    const f = this.frame();
    const x = Math.round(this.sx(Math.min(time, this.sx.domain[1]))) + 0.5;
    context.save();
    context.strokeStyle = this.palette["chart-title"];
    context.globalAlpha = 0.55;
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(x, f.top);
    context.lineTo(x, f.bottom);
    context.stroke();
    context.restore();
  }

  overlayColour(overlay) {
    return overlayColour(this.palette, overlay);
  }

  /** The colour of an overlay's x(t), distinct from its v(t). */
  overlayColourX(overlay) {
    return overlayColour(this.palette, overlay, "colourX", "--c-overlay-x");
  }
}

/** Position x(t) and velocity v(t) on one time axis. */
export class StateChart extends TimeChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const { path } = this.ideal;
    this.position = positionSegments(path);
    this.velocity = velocitySegments(path);
    const values = extent([bounds(this.position).y, path.x, path.v, [0], ...this.overlays.flatMap((o) => [o.x, o.v])]);
    this.sx = scale(timeDomain(this.ideal, this.overlays), [f.left, f.right]);
    this.sy = scale(pad(values, 0.1), [f.bottom, f.top]);
  }

  paintStatic(context) {
    const p = this.palette;
    const f = this.frame();
    const { sx, sy } = this;
    const xTicks = niceTicks(sx.domain[0], sx.domain[1], Math.max(3, Math.floor((f.right - f.left) / 80)));
    const yTicks = niceTicks(sy.domain[0], sy.domain[1], Math.max(2, Math.floor((f.bottom - f.top) / 40)));
    this.paintAxes(context, sx, sy, xTicks, yTicks, "time t (s)", "x (m), v (m/s)");

    context.save();
    this.clipToFrame(context);
    context.strokeStyle = p["chart-axis"];
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(f.left, Math.round(sy(0)) + 0.5);
    context.lineTo(f.right, Math.round(sy(0)) + 0.5);
    context.stroke();

    context.lineWidth = 2.5;
    context.lineJoin = "round";
    context.strokeStyle = p["c-x"];
    bezier(context, this.position, sx, sy);
    context.stroke();
    context.strokeStyle = p["c-v"];
    context.setLineDash([7, 4]);
    bezier(context, this.velocity, sx, sy);
    context.stroke();
    context.setLineDash([]);

    // Overlays on top: x dotted, v dash-dotted, both unlike the ideal's solid x and dashed v, and
    // each in its own colour, so the two stay apart where they run close together near zero.
    for (const overlay of this.overlays) {
      if (!overlay.t) continue;
      context.lineWidth = 2.25;
      for (const [series, dash, cap, colour] of [[overlay.x, [0.1, 4.5], "round", this.overlayColourX(overlay)], [overlay.v, [9, 3, 2, 3], "butt", this.overlayColour(overlay)]]) {
        if (!series) continue;
        context.strokeStyle = colour;
        context.setLineDash(dash);
        context.lineCap = cap;
        polyline(context, overlay.t, series, sx, sy);
        context.stroke();
      }
      context.setLineDash([]);
      context.lineCap = "butt";
    }
    context.restore();

    this.paintTimeMarks(context);
  }

  paintCursor(context, time) {
    const p = this.palette;
    const { path, t_final: end } = this.ideal;
    this.paintTimeCursor(context, time);
    const cx = this.sx(Math.min(time, end));
    const state = stateAt(path, time);
    dot(context, cx, this.sy(state.x), 4.5, p["c-x"], p["c-marker-ring"]);
    dot(context, cx, this.sy(state.v), 4.5, p["c-v"], p["c-marker-ring"]);
    for (const overlay of this.overlays) {
      if (!overlay.t) continue;
      const ox = this.sx(Math.min(time, overlay.t[overlay.t.length - 1]));
      for (const [series, colour] of [[overlay.x, this.overlayColourX(overlay)], [overlay.v, this.overlayColour(overlay)]]) {
        if (series) dot(context, ox, this.sy(interpolate(overlay.t, series, time)), 3.5, colour, p["c-marker-ring"]);
      }
    }
  }
}

/** The control u(t): ideally one limit, then the other, zero from t_final on (zero throughout at
 *  the origin); an overlay's control may take any value in between. */
export class ControlChart extends TimeChart {
  layout() {
    if (!this.ideal) return;
    const f = this.frame();
    const values = extent([this.ideal.controls, ...this.overlays.map((o) => o.u)]);
    const top = (Math.max(Math.abs(values[0]), Math.abs(values[1])) || 1) * 1.3;
    this.sx = scale(timeDomain(this.ideal, this.overlays), [f.left, f.right]);
    this.sy = scale([-top, top], [f.bottom, f.top]);
  }

  /** The step path of u over t: u[i] holds from t[i] to t[i+1], then u = 0 after the end. */
  stepPath(context, t, u, end) {
    const { sx, sy } = this;
    context.beginPath();
    context.moveTo(sx(t[0]), sy(u[0]));
    for (let i = 1; i < t.length; i += 1) {
      context.lineTo(sx(t[i]), sy(u[i - 1]));
      context.lineTo(sx(t[i]), sy(u[i]));
    }
    context.lineTo(sx(end), sy(u[u.length - 1]));
  }

  paintStatic(context) {
    const p = this.palette;
    const f = this.frame();
    const { sx, sy } = this;
    const { path, controls } = this.ideal;
    const xTicks = niceTicks(sx.domain[0], sx.domain[1], Math.max(3, Math.floor((f.right - f.left) / 80)));
    const yTicks = { step: Math.min(-controls[0], controls[1]), values: [controls[0], 0, controls[1]] };
    this.paintAxes(context, sx, sy, xTicks, yTicks, "time t (s)", "u (m/s²)", (value) => (value === 0 ? "0" : fixed3(value).replace(/\.?0+$/, "")));

    context.save();
    this.clipToFrame(context);
    context.strokeStyle = p["chart-axis"];
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(f.left, Math.round(sy(0)) + 0.5);
    context.lineTo(f.right, Math.round(sy(0)) + 0.5);
    context.stroke();

    // Each arc: a tinted bar to zero and a thick line at its level; then zero to the end.
    const pieces = path.u.map((u, i) => ({ u, from: path.t[i], to: path.t[i + 1] }));
    pieces.push({ u: 0, from: path.t[path.t.length - 1], to: sx.domain[1] });
    for (const piece of pieces) {
      if (piece.u === 0) continue;
      context.fillStyle = piece.u < 0 ? p["region-minus"] : p["region-plus"];
      const y0 = sy(0);
      const y1 = sy(piece.u);
      context.fillRect(sx(piece.from), Math.min(y0, y1), sx(piece.to) - sx(piece.from), Math.abs(y1 - y0));
    }
    context.lineWidth = 3;
    context.lineCap = "round";
    context.lineJoin = "round";
    for (let k = 0; k < pieces.length; k += 1) {
      const piece = pieces[k];
      context.strokeStyle = controlColour(p, piece.u);
      context.beginPath();
      context.moveTo(sx(piece.from), sy(piece.u));
      context.lineTo(sx(piece.to), sy(piece.u));
      context.stroke();
      const next = pieces[k + 1];
      if (next) {
        context.strokeStyle = p["c-curve"];
        context.lineWidth = 1.5;
        context.beginPath();
        context.moveTo(sx(next.from), sy(piece.u));
        context.lineTo(sx(next.from), sy(next.u));
        context.stroke();
        context.lineWidth = 3;
      }
    }

    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.u) continue;
      context.strokeStyle = this.overlayColour(overlay);
      context.lineWidth = 1.5;
      context.lineCap = "butt";
      context.lineJoin = "miter";
      this.stepPath(context, overlay.t, overlay.u, overlay.t[overlay.t.length - 1]);
      context.stroke();
    }
    context.restore();

    this.paintTimeMarks(context);
  }

  paintCursor(context, time) {
    const p = this.palette;
    this.paintTimeCursor(context, time);
    const value = stateAt(this.ideal.path, time).u;
    dot(context, this.sx(Math.min(time, this.sx.domain[1])), this.sy(value), 5, controlColour(p, value), p["c-marker-ring"]);
    for (const overlay of this.overlays) {
      if (!overlay.t || !overlay.u) continue;
      const ox = this.sx(Math.min(time, overlay.t[overlay.t.length - 1]));
      dot(context, ox, this.sy(stepAt(overlay.t, overlay.u, time)), 4, this.overlayColour(overlay), p["c-marker-ring"]);
    }
  }
}

/** Resizes each chart to its canvas's box as it changes, then calls `then`. */
export function observeSizes(charts, then) {
  const byCanvas = new Map(charts.map((chart) => [chart.canvas, chart]));
  const observer = new ResizeObserver((entries) => {
    for (const entry of entries) {
      const chart = byCanvas.get(entry.target);
      const { width, height } = entry.contentRect;
      const ratio = window.devicePixelRatio || 1;
      // The exact device-pixel box avoids resampling blur; it is trusted when it agrees with
      // devicePixelRatio (emulated screens can report CSS pixels there).
      const box = entry.devicePixelContentBoxSize && entry.devicePixelContentBoxSize[0];
      const exact = box && Math.abs(box.inlineSize - width * ratio) <= 1 && Math.abs(box.blockSize - height * ratio) <= 1;
      chart.resize(width, height, exact ? box.inlineSize : Math.round(width * ratio), exact ? box.blockSize : Math.round(height * ratio));
    }
    then();
  });
  for (const chart of charts) {
    try {
      observer.observe(chart.canvas, { box: "device-pixel-content-box" });
    } catch {
      observer.observe(chart.canvas);
    }
  }
  return observer;
}

/** One chart of its own (a panel's), sized and coloured like the page's; returns its repaint. */
export function mountChart(chart) {
  chart.setPalette(readPalette());
  const paint = () => chart.render(0);
  observeSizes([chart], paint);
  window.matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => {
    chart.setPalette(readPalette());
    paint();
  });
  return paint;
}

/**
 * The three charts of the page, kept in step: one ideal case, one set of overlays, one time.
 * Sizing follows each canvas's box (ResizeObserver); colours follow the colour scheme.
 */
export class ChartSet {
  /** `glance`, optional: a second, compact phase plane (the phone's pinned view). */
  constructor({ phase, state, control, glance }) {
    this.charts = [new PhasePlaneChart(phase), new StateChart(state), new ControlChart(control)];
    if (glance) this.charts.push(new PhasePlaneChart(glance));
    this.time = 0;
    this.onRepaint = null;
    const palette = readPalette();
    for (const chart of this.charts) chart.setPalette(palette);

    this.observer = observeSizes(this.charts, () => this.render());

    const scheme = window.matchMedia("(prefers-color-scheme: dark)");
    scheme.addEventListener("change", () => this.refreshPalette());
  }

  refreshPalette() {
    const palette = readPalette();
    for (const chart of this.charts) chart.setPalette(palette);
    this.render();
  }

  /** The ideal case (see the top of this file). */
  setIdeal(ideal) {
    for (const chart of this.charts) chart.setIdeal(ideal);
    this.render();
  }

  /** The phase-plane charts: the main one first, then the phone's glance. */
  get phaseCharts() {
    return this.charts.filter((chart) => chart instanceof PhasePlaneChart);
  }

  /** A layer painted under the phase plane's curves instead of its two shaded regions:
   *  { paint(context, chart) }, or null for the regions. */
  setUnderlay(underlay) {
    for (const chart of this.phaseCharts) {
      chart.underlay = underlay;
      chart.stale = true;
    }
    this.render();
  }

  /** Holds the phase plane's view where it is (true) or lets it fit the case again (false). */
  freezeView(frozen) {
    for (const chart of this.phaseCharts) {
      chart.frozenView = frozen && chart.sx ? { x: chart.sx.domain, v: chart.sy.domain } : null;
      chart.stale = true;
    }
    this.render();
  }

  /** Extra trajectories to draw over the ideal one, e.g. a closed-loop simulation. */
  setOverlays(overlays) {
    for (const chart of this.charts) chart.setOverlays(overlays || []);
    this.render();
  }

  setTime(time) {
    this.time = time;
    this.render();
  }

  render() {
    let repainted = false;
    for (const chart of this.charts) repainted = chart.render(this.time) || repainted;
    if (repainted && this.onRepaint) this.onRepaint();
  }
}
