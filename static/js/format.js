// format.js — how numbers from the API are written on the page: three decimals, a true minus
// sign (U+2212) and the unit after a space, e.g. "−3.000 m/s²". Part of the module map in api.js.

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
