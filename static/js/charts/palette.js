// charts/palette.js — the one palette of every chart: the CSS custom properties of
// static/styles.css (`--chart-*` for the frame, `--c-*` for what is drawn, `--region-*` for
// shading), read once per colour scheme. Each colour is stated once, in styles.css (:root and its
// dark block), so the page, the embed and any server-side figure read the same values. A chart
// names colours by key ("c-plus"), never by value.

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
