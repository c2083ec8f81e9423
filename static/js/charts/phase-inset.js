// charts/phase-inset.js — the phase plane's inset: with an overlay (a simulated run) that comes
// near the target, a magnified view of the target's neighbourhood, where a sampled law chatters
// and a boundary layer or a hand-over makes its difference. Functions of the PhasePlaneChart
// they draw on (its scales, frame, arcs and palette).

import { bounds } from "../arcs.js";
import { MINUS } from "../format.js";
import { scale } from "./scale.js";
import { paintArcs, paintCurve, paintOverlays } from "./phase-arcs.js";

/** A positive number to two significant digits, for the inset's extent: "0.35", "1.2", "40". */
function twoDigits(value) {
  return String(Number(value.toPrecision(2))).replace("-", MINUS);
}

/** How much the phase plane's inset magnifies the neighbourhood of the origin. */
export const INSET_ZOOM = 20;

/**
 * With an overlay that comes near the target, a view of it magnified INSET_ZOOM times, where a
 * sampled law chatters and a boundary layer or a hand-over makes its difference. It sits in the
 * corner the ideal path never visits: lower left when the path lies right of the target (a
 * start above the curve stays right of or above it), upper right in the mirror case. Same shape
 * as the plot, so x and v are magnified alike.
 */
export function insetLayout(chart) {
  if (!chart.overlays.some((o) => o.x && o.v)) return null;
  const f = chart.frame();
  const plotW = f.right - f.left;
  const plotH = f.bottom - f.top;
  const [tx, tv] = chart.ideal.target;
  const box = bounds(chart.arcs);
  const lowerLeft = !(box.x[0] < tx) || (box.x[0] + box.x[1]) / 2 >= tx;
  // It must stay inside its quadrant, clear of the target and of the region name below it.
  const roomX = lowerLeft ? chart.sx(tx) - f.left - 14 : f.right - chart.sx(tx) - 14;
  const roomY = lowerLeft ? f.bottom - chart.sy(tv) - 34 : chart.sy(tv) - f.top - 34;
  const width = Math.round(Math.min(260, plotW * 0.34, roomX, (roomY * plotW) / plotH));
  if (!(width >= 80)) return null;
  const height = Math.round((width * plotH) / plotW);
  const left = lowerLeft ? f.left + 10 : f.right - 10 - width;
  const top = lowerLeft ? f.bottom - 30 - height : f.top + 30;
  const halfX = (width * (chart.sx.domain[1] - chart.sx.domain[0])) / (2 * INSET_ZOOM * plotW);
  const halfV = (height * (chart.sy.domain[1] - chart.sy.domain[0])) / (2 * INSET_ZOOM * plotH);
  // Nothing to magnify if no overlay comes near the target (an open-loop miss, say).
  const near = (o) => o.x && o.v && o.x.some((value, i) => Math.abs(value - tx) <= halfX && Math.abs(o.v[i] - tv) <= halfV);
  if (!chart.overlays.some(near)) return null;
  return {
    left, top, width, height, halfX, halfV, tx, tv,
    zx: scale([tx - halfX, tx + halfX], [left, left + width]),
    zy: scale([tv - halfV, tv + halfV], [top + height, top]),
  };
}

export function paintInset(chart, context, inset) {
  const p = chart.palette;
  const { left, top, width, height, zx, zy, tx, tv } = inset;
  const { curve } = chart.ideal;

  // Where the inset looks, marked on the main plot.
  context.save();
  context.strokeStyle = p["chart-title"];
  context.globalAlpha = 0.7;
  context.lineWidth = 1;
  context.strokeRect(Math.round(chart.sx(tx - inset.halfX)) + 0.5, Math.round(chart.sy(tv + inset.halfV)) + 0.5,
    Math.round(chart.sx(tx + inset.halfX) - chart.sx(tx - inset.halfX)), Math.round(chart.sy(tv - inset.halfV) - chart.sy(tv + inset.halfV)));
  context.restore();

  context.save();
  context.fillStyle = p["chart-bg"];
  context.fillRect(left, top, width, height);
  context.beginPath();
  context.rect(left, top, width, height);
  context.clip();
  chart.paintRegions(context, zx, zy, top - 50, top + height + 50, left - 50, left + width + 50);
  context.strokeStyle = p["chart-axis"];
  context.lineWidth = 1;
  context.beginPath();
  context.moveTo(Math.round(zx(tx)) + 0.5, top);
  context.lineTo(Math.round(zx(tx)) + 0.5, top + height);
  context.moveTo(left, Math.round(zy(tv)) + 0.5);
  context.lineTo(left + width, Math.round(zy(tv)) + 0.5);
  context.stroke();
  if (curve) paintCurve(context, p, curve, zx, zy, 1.5);
  paintArcs(context, p, chart.arcs, zx, zy, 3, false);
  paintOverlays(context, p, chart.overlays, zx, zy, 2);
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
export function paintInsetText(chart, context, inset) {
  const p = chart.palette;
  const { left, top, width, height } = inset;
  context.save();
  context.font = chart.font(chart.compact ? 10 : 11, 600);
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
  const lineHeight = chart.compact ? 12 : 13;
  lines.forEach((text, k) => {
    const y = k === 0 ? top + 5 : top + height - 5 - (lines.length - k) * lineHeight;
    context.strokeText(text, left + 6, y);
    context.fillStyle = k === 0 ? p["chart-title"] : p["chart-text"];
    context.fillText(text, left + 6, y);
  });
  context.restore();
}
