// format.js — how numbers from the API are written on the page: three decimals, a true minus
// sign (U+2212) and the unit after a space, e.g. "−3.000 m/s²"; and symbols in page text typeset
// as the HTML typesets them (richText). Part of the front end mapped in the README.

export const MINUS = "\u2212";

/** "4.066", "−3.000"; a value that rounds to zero is written without a sign. */
export function fixed3(value) {
  if (typeof value !== "number" || !Number.isFinite(value)) return "—";
  let text = value.toFixed(3);
  if (/^-0\.0*$/.test(text)) text = text.slice(1);
  return text.replace("-", MINUS);
}

/** fixed3 with a unit: "4.066 s". */
export function quantity(value, unit) {
  return `${fixed3(value)} ${unit}`;
}

/** A control value with an explicit sign, for legends and labels: "+3.000 m/s²". */
export function signedControl(value) {
  if (typeof value !== "number" || !Number.isFinite(value)) return "—";
  const text = quantity(value, "m/s²");
  return value > 0 ? `+${text}` : text;
}

/** Axis tick labels: as few decimals as the tick step needs. */
export function tick(value, step) {
  const magnitude = Math.max(Math.abs(value), Math.abs(step));
  let text;
  if (magnitude >= 1e6 || (step < 1e-4 && step > 0)) {
    text = value === 0 ? "0" : value.toExponential(Math.max(0, Math.min(3, -Math.floor(Math.log10(step / magnitude)) - 1)));
  } else {
    const decimals = Math.max(0, Math.min(6, -Math.floor(Math.log10(step) + 1e-9)));
    text = value.toFixed(decimals);
    if (/^-0(\.0*)?$/.test(text)) text = text.slice(1);
  }
  return text.replace("-", MINUS);
}

/** Symbols written the way the page's HTML writes them: u_max, u_min, t_switch, t_final, t_settle
 *  as a letter with a subscript, and likewise x0 and v0. Nothing else in the text changes. */
const SYMBOL = /\b([a-z])_(max|min|switch|final|settle)\b|\b([xv])0\b/g;

/** `text` as a fragment of text nodes and <var>/<sub> elements, to append where textContent
 *  would show the plain names. */
export function richText(text) {
  const fragment = document.createDocumentFragment();
  let last = 0;
  for (const match of text.matchAll(SYMBOL)) {
    fragment.append(text.slice(last, match.index));
    const symbol = document.createElement("var");
    symbol.textContent = match[1] || match[3];
    const sub = document.createElement("sub");
    sub.textContent = match[2] || "0";
    fragment.append(symbol, sub);
    last = match.index + match[0].length;
  }
  fragment.append(text.slice(last));
  return fragment;
}
