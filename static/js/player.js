// player.js — the animation clock: real time times a speed factor, looping over [0, t_final]
// with a short rest at the target before each new run. It only produces a time; the charts
// decide what that time looks like. Part of the module map in api.js.

const REST_AT_TARGET_S = 0.8;
const LONGEST_FRAME_S = 0.1;

export class Player {
  #onTime;
  #onState;
  #frame = 0;
  #last = 0;
  #elapsed = 0;
  duration = 0;
  speed = 1;
  playing = false;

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
    if (this.duration === 0) this.pause();
  }

  setSpeed(speed) {
    if (Number.isFinite(speed) && speed > 0) this.speed = speed;
  }

  play() {
    if (this.playing || this.duration === 0) return;
    if (this.#elapsed >= this.duration) this.#elapsed = 0;
    this.playing = true;
    this.#last = performance.now();
    this.#frame = requestAnimationFrame((now) => this.#tick(now));
    this.#onState(true);
  }

  pause() {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.#frame);
    this.#frame = 0;
    this.#onState(false);
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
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

  #tick(now) {
    const step = Math.min(Math.max(0, (now - this.#last) / 1000), LONGEST_FRAME_S);
    this.#last = now;
    this.#elapsed += step * this.speed;
    if (this.#elapsed > this.duration + REST_AT_TARGET_S * this.speed) this.#elapsed = 0;
    this.#onTime(this.time);
    this.#frame = requestAnimationFrame((next) => this.#tick(next));
  }
}
