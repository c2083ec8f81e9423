// charts/palette.js — the one palette of every chart: the CSS custom properties of
// static/styles.css (`--chart-*` for the frame, `--c-*` for what is drawn, `--region-alpha` for
// shading), read once per colour scheme. Each colour is stated once, in styles.css (:root and its
// dark block), so the page, the embed and any server-side figure read the same values. A chart
// names colours by key ("c-plus"), never by value.

const PALETTE_KEYS = [
  "chart-bg", "chart-grid", "chart-axis", "chart-text", "chart-title", "c-minus", "c-plus",
  "c-curve", "c-x", "c-v", "c-switch", "c-marker-ring", "c-overlay", "c-overlay-x",
];

/** `colour` ("#rrggbb" or "#rgb") at `alpha` (0…1) as "rgb(r g b / a)"; any other colour as it is. */
export function withAlpha(colour, alpha) {
  const hex = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(colour.trim());
  if (!hex) return colour;
  const digits = hex[1].length === 3 ? [...hex[1]].map((c) => c + c) : hex[1].match(/../g);
  const [r, g, b] = digits.map((pair) => parseInt(pair, 16));
  return `rgb(${r} ${g} ${b} / ${Number(alpha.toFixed(4))})`;
}

/** The chart colours and font, read from the CSS custom properties of the page. */
export function readPalette() {
  const root = getComputedStyle(document.documentElement);
  const palette = {};
  for (const key of PALETTE_KEYS) palette[key] = root.getPropertyValue(`--${key}`).trim() || "#888";
  // The shaded regions are their control's colour, faint.
  const alpha = parseFloat(root.getPropertyValue("--region-alpha")) / 100 || 0.09;
  palette["region-minus"] = withAlpha(palette["c-minus"], alpha);
  palette["region-plus"] = withAlpha(palette["c-plus"], alpha);
  palette.font = getComputedStyle(document.body).fontFamily || "system-ui, sans-serif";
  return palette;
}

/** An overlay's colour: its own key (e.g. "--c-overlay-x"), else the fallback key. */
export function overlayColour(palette, overlay, key = "colour", fallback = "--c-overlay") {
  return palette[(overlay[key] || fallback).replace(/^--/, "")] || palette[fallback.slice(2)];
}

/** The colour of a control level: the lower bound, the upper one, or zero (coasting). */
export function controlColour(palette, u) {
  if (u < 0) return palette["c-minus"];
  if (u > 0) return palette["c-plus"];
  return palette["c-curve"];
}
