// exercise/address.js — which problem the play page shows, read from its address: the exercise's
// code `e`, and a `seed` or a `learner` (GET /exercise/problem takes either). Without both, the
// page draws a seed and writes it into the address, so that a reload or a bookmark gives the same
// problem. Pure: the caller reads location and calls history.replaceState.

/** The largest seed the API takes (a 32-bit unsigned integer). */
export const MAX_SEED = 4294967295;

/** `text` as a seed, or null when it is not a whole number in [0, MAX_SEED]. */
export function seedOf(text) {
  if (typeof text !== "string" || !/^\d{1,10}$/.test(text)) return null;
  const seed = Number(text);
  return seed <= MAX_SEED ? seed : null;
}

/**
 * What the query string `search` asks for: { e, who } where `who` is { seed } or { learner }
 * (a learner wins over a seed, as a course's identity is what a course page frames), or null when
 * neither is given (or the seed is not one); `e` is null without a code.
 */
export function problemOf(search) {
  const query = new URLSearchParams(search);
  const e = query.get("e") || null;
  const learner = query.get("learner");
  if (learner) return { e, who: { learner } };
  const seed = seedOf(query.get("seed"));
  return { e, who: seed === null ? null : { seed } };
}

/** A seed drawn uniformly from [0, MAX_SEED] with `random` (crypto.getRandomValues' shape). */
export function drawSeed(random = globalThis.crypto) {
  return random.getRandomValues(new Uint32Array(1))[0];
}

/** The query string `search` with `seed` in it (and no learner: a drawn problem is anyone's). */
export function searchWithSeed(search, seed) {
  const query = new URLSearchParams(search);
  query.delete("learner");
  query.set("seed", String(seed));
  return `?${query}`;
}
