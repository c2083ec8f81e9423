// charts/base.js — the canvas base every chart is built on: device-pixel sizing
// (devicePixelContentBoxSize), the static layer painted into an off-screen cache when the data,
// size or palette changes, and per animation frame only the cache copied and the cursor drawn;
// the frame, the axes (grid, ticks, titles) and haloed labels. A chart subclasses CanvasChart
// with layout(), paintStatic(context) and paintCursor(context, time), and takes its data as
// columns and options through setIdeal (uPlot's shape), never the API's answer.

import { tick } from "../format.js";
import { readPalette } from "./palette.js";
import { niceTicks } from "./scale.js";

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

  /** Takes what the static layer is painted from (the data, the overlays or the palette) and
   *  marks the cache stale. */
  restage(fields) {
    Object.assign(this, fields);
    this.stale = true;
  }

  setIdeal(ideal) {
    this.restage({ ideal });
  }

  setOverlays(overlays) {
    this.restage({ overlays });
  }

  setPalette(palette) {
    this.restage({ palette });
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
    // A page may say why there is nothing to draw (the crane at distance 0: no move).
    context.fillText(this.emptyText || "Waiting for a valid case…", this.width / 2, this.height / 2);
  }

  /** Round ticks of `sx` across the frame, about one every 80 CSS pixels and at least `count`
   *  (`least`: niceTicks'). */
  xTicks(sx, count = 3, least = 0) {
    const f = this.frame();
    return niceTicks(sx.domain[0], sx.domain[1], Math.max(count, Math.floor((f.right - f.left) / 80)), least);
  }

  /** Round ticks of `sy` up the frame, about one every `spacing` CSS pixels and at least `count`. */
  yTicks(sy, spacing, count = 3, least = 0) {
    const f = this.frame();
    return niceTicks(sy.domain[0], sy.domain[1], Math.max(count, Math.floor((f.bottom - f.top) / spacing)), least);
  }

  /** Saves the context and clips it to the frame (the caller restores it), then draws the axis
   *  lines through zero of the chart's scales: the level one (y = 0) unless `level` is false, and
   *  the upright one (x = 0) where `upright`. */
  clipWithZeroLines(context, { level = true, upright = false } = {}) {
    const f = this.frame();
    context.save();
    this.clipToFrame(context);
    context.strokeStyle = this.palette["chart-axis"];
    context.lineWidth = 1;
    context.beginPath();
    if (upright) {
      context.moveTo(Math.round(this.sx(0)) + 0.5, f.top);
      context.lineTo(Math.round(this.sx(0)) + 0.5, f.bottom);
    }
    if (level) {
      context.moveTo(f.left, Math.round(this.sy(0)) + 0.5);
      context.lineTo(f.right, Math.round(this.sy(0)) + 0.5);
    }
    context.stroke();
  }

  /** The cursor of a chart over time: a faint upright line at the animation's `time`. */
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
    const size = this.compact ? 11 : 12;
    context.textAlign = "left";
    context.textBaseline = "bottom";
    this.paintText(context, xTitle, (f.left + f.right) / 2 - this.textWidth(context, xTitle, size, 600) / 2, this.height - 4, size, 600);
    context.translate(14, (f.top + f.bottom) / 2);
    context.rotate(-Math.PI / 2);
    context.textBaseline = "middle";
    this.paintText(context, yTitle, -this.textWidth(context, yTitle, size, 600) / 2, 0, size, 600);
    context.restore();
  }

  /** The width of `text` as paintText draws it. */
  textWidth(context, text, size, weight) {
    return symbolParts(text).reduce((sum, part) => {
      context.font = this.font(part.sub ? Math.round(size * 0.78) : size, weight);
      return sum + context.measureText(part.text).width;
    }, 0);
  }

  /** Text from `left` (textAlign left, the context's baseline) with a symbol such as u_max
   *  typeset as the page's HTML sets it, u with "max" lowered and smaller; `stroke` draws the
   *  halo instead of the fill. */
  paintText(context, text, left, y, size, weight, stroke = false) {
    let x = left;
    for (const part of symbolParts(text)) {
      context.font = this.font(part.sub ? Math.round(size * 0.78) : size, weight);
      const at = part.sub ? y + Math.round(size * 0.3) : y;
      if (stroke) context.strokeText(part.text, x, at);
      else context.fillText(part.text, x, at);
      x += context.measureText(part.text).width;
    }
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
    const size = this.compact ? 11 : 12;
    const width = this.textWidth(context, text, size, weight);
    let left = align === "left" ? x : align === "right" ? x - width : x - width / 2;
    left = Math.min(Math.max(left, f.left + 3), f.right - width - 3);
    let top = baseline === "bottom" ? y - 12 : baseline === "top" ? y : y - 6;
    top = Math.min(Math.max(top, f.top + 2), f.bottom - 14);
    context.textAlign = "left";
    context.textBaseline = "top";
    context.lineJoin = "round";
    context.lineWidth = 4;
    context.strokeStyle = this.palette["chart-bg"];
    this.paintText(context, text, left, top, size, weight, true);
    context.fillStyle = colour;
    this.paintText(context, text, left, top, size, weight);
    context.restore();
  }
}

/** A symbol written u_max (as format.js richText finds them): a letter and its subscript. */
const SYMBOL = /\b([a-z])_(max|min|switch|final|settle|target)\b/g;

/** `text` in parts, each { text, sub }: the subscripts of its symbols apart from the rest. */
export function symbolParts(text) {
  const parts = [];
  let last = 0;
  for (const match of text.matchAll(SYMBOL)) {
    parts.push({ text: text.slice(last, match.index) + match[1], sub: false }, { text: match[2], sub: true });
    last = match.index + match[0].length;
  }
  parts.push({ text: text.slice(last), sub: false });
  return parts.filter((part) => part.text !== "");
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
