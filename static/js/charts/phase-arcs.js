// charts/phase-arcs.js — the ideal path's arcs in the phase plane, each in the colour of its
// control, drawn exactly as quadratic Bézier segments (arcs.js).

import { pointOn } from "../arcs.js";
import { arrowhead, bezier } from "./draw.js";
import { controlColour } from "./palette.js";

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
