// charts/phase-arcs.js — the ideal path's arcs in the phase plane, each in the colour of its
// control, drawn exactly as quadratic Bézier segments (arcs.js); the switching curve, dashed; and
// the overlays' sampled paths.

import { pointOn } from "../arcs.js";
import { arrowhead, bezier, polyline } from "./draw.js";
import { controlColour, overlayColour } from "./palette.js";

/** The arcs of the ideal path in the phase plane, each in the colour of its control, with an
 *  arrow at its middle showing the direction of motion. */
export function paintArcs(context, palette, seg, sx, sy, width, arrows) {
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

/** The switching curve (Bézier segments, as the arcs), dashed. */
export function paintCurve(context, palette, curve, sx, sy, width) {
  context.setLineDash([7, 5]);
  context.lineWidth = width;
  context.strokeStyle = palette["c-curve"];
  bezier(context, curve, sx, sy);
  context.stroke();
  context.setLineDash([]);
}

/** Each overlay's path (a simulated run's samples) in the phase plane, dashed in its colour, so
 *  that the ideal arc shows through the gaps where they coincide. */
export function paintOverlays(context, palette, overlays, sx, sy, width) {
  for (const overlay of overlays) {
    if (!overlay.x || !overlay.v) continue;
    context.setLineDash([6, 4]);
    context.lineWidth = width;
    context.lineCap = "butt";
    context.strokeStyle = overlayColour(palette, overlay);
    polyline(context, overlay.x, overlay.v, sx, sy);
    context.stroke();
    context.setLineDash([]);
  }
}
