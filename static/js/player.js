// player.js — the animation clock: real time times a speed factor, looping over [0, t_final]
// with a short rest at the target before each new run. It only produces a time; the charts
// decide what that time looks like. Part of the front end mapped in the README.
//
// Idle costs nothing: after each grant (Play, a change, a hover) the motion plays at most
// LOOPS runs and never past GRANT_MS, then rests at the end and asks for no more frames. While
// the charts are off screen or the tab is hidden (setVisible(false)) it asks for none either.

const REST_AT_TARGET_S = 0.8;
const LONGEST_FRAME_S = 0.1;
/** Runs per grant, and the wall time a grant lasts (under the 15 s the page promises). */
const LOOPS = 3;
const GRANT_MS = 14000;

export class Player {
  #onTime;
  #onState;
  #frame = 0;
  #last = 0;
  #elapsed = 0;
  #runsLeft = 0;
  #grantEnd = 0;
  #visible = true;
  duration = 0;
  speed = 1;
  playing = false;
  /** True once the user paused (or, with reduced motion, until the user plays): a change or a
   *  hover then does not start the motion. */
  held = false;

  /**
   * @param {(time: number) => void} onTime  called with the animation time on every change
   * @param {(playing: boolean) => void} onState  called when play/pause changes
   */
  constructor(onTime, onState) {
    this.#onTime = onTime;
    this.#onState = onState;
  }

  get time() {
    return Math.min(this.#elapsed, this.duration);
  }

  /** A new trajectory: keep the current time if it still fits, else start over. */
  setDuration(duration) {
    this.duration = Number.isFinite(duration) && duration > 0 ? duration : 0;
    if (this.#elapsed > this.duration) this.#elapsed = 0;
    // A run of length zero has nothing to play.
    if (this.duration === 0) this.#stop();
  }

  setSpeed(speed) {
    if (Number.isFinite(speed) && speed > 0) this.speed = speed;
  }

  /** The user's Play. */
  play() {
    this.held = false;
    this.#start();
  }

  /** The user's Pause: the motion waits for Play. */
  pause() {
    this.held = true;
    this.#stop();
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  /** Something changed or the pointer came by: play again (a fresh grant) unless held. */
  nudge() {
    if (this.held || this.duration === 0) return;
    if (this.playing) this.#grant();
    else this.#start();
  }

  /** Off screen or in a hidden tab no frame is asked for; back in view the motion goes on. */
  setVisible(visible) {
    this.#visible = visible;
    if (!visible) this.#cancel();
    else if (this.playing) {
      this.#grant();
      this.#schedule();
    }
  }

  /** Jump to `time` (seconds, clamped to the run). */
  seek(time) {
    this.#elapsed = Math.min(Math.max(0, time), this.duration);
    this.#onTime(this.time);
  }

  restart() {
    this.seek(0);
    this.play();
  }

  #start() {
    if (this.duration === 0) return;
    if (this.#elapsed >= this.duration) this.#elapsed = 0;
    this.#grant();
    if (!this.playing) {
      this.playing = true;
      this.#onState(true);
    }
    this.#schedule();
  }

  #grant() {
    this.#runsLeft = LOOPS;
    this.#grantEnd = performance.now() + GRANT_MS;
  }

  #schedule() {
    if (this.#frame || !this.playing || !this.#visible) return;
    this.#last = performance.now();
    this.#frame = requestAnimationFrame((now) => this.#tick(now));
  }

  #cancel() {
    cancelAnimationFrame(this.#frame);
    this.#frame = 0;
  }

  #stop() {
    this.#cancel();
    if (!this.playing) return;
    this.playing = false;
    this.#onState(false);
  }

  #tick(now) {
    this.#frame = 0;
    const step = Math.min(Math.max(0, (now - this.#last) / 1000), LONGEST_FRAME_S);
    this.#last = now;
    this.#elapsed += step * this.speed;
    if (this.#elapsed > this.duration + REST_AT_TARGET_S * this.speed) {
      this.#runsLeft -= 1;
      // Another run only if the grant has one left and time for all of it; else rest at the end.
      const runMs = ((this.duration / this.speed) + REST_AT_TARGET_S) * 1000;
      if (this.#runsLeft <= 0 || now + runMs > this.#grantEnd) {
        this.#elapsed = this.duration;
        this.#onTime(this.time);
        this.#stop();
        return;
      }
      this.#elapsed = 0;
    }
    this.#onTime(this.time);
    // A run longer than the grant stops where it is; Play goes on from there.
    if (now >= this.#grantEnd) this.#stop();
    else this.#frame = requestAnimationFrame((next) => this.#tick(next));
  }
}

/** A Player behind a play button: the button's aria-pressed and its `.play-label` say the
 *  state, a click toggles it; the motion is held under reduced motion and asks for no frames
 *  while `canvas` is out of view. `onTime(time)` draws the moment. */
export function playerFor(button, canvas, reducedMotion, onTime) {
  const player = new Player(onTime, (playing) => {
    button.setAttribute("aria-pressed", String(playing));
    button.querySelector(".play-label").textContent = playing ? "Pause" : "Play";
  });
  player.held = reducedMotion.matches;
  button.addEventListener("click", () => player.toggle());
  new IntersectionObserver((entries) => player.setVisible(entries[entries.length - 1].isIntersecting)).observe(canvas);
  return player;
}
