// page/animation.js — the animation's controls: Play/Pause, the speed, the scrubber and the
// clock, around a Player (player.js) that moves the charts' time. Off screen or in a hidden tab
// the animation asks for no frames; with reduced motion it waits for Play.

import { fixed3 } from "../format.js";
import { Player } from "../player.js";

export class Animation {
  constructor(root, charts, reducedMotion) {
    const $ = (selector) => root.querySelector(selector);
    this.playButton = $("#play");
    this.scrub = $("#scrub");
    this.clock = $("#clock");
    const speed = $("#speed");
    this.player = new Player(
      (time) => {
        charts.setTime(time);
        this.showClock(time);
      },
      (playing) => {
        this.playButton.setAttribute("aria-pressed", String(playing));
        this.playButton.querySelector(".play-label").textContent = playing ? "Pause" : "Play";
      },
    );
    const player = this.player;
    player.held = reducedMotion.matches;
    this.playButton.addEventListener("click", () => player.toggle());
    // The pointer over the charts asks for the motion again.
    const chartsPanel = $(".charts");
    chartsPanel.addEventListener("pointerenter", () => player.nudge());
    let onScreen = true;
    const showVisibility = () => player.setVisible(onScreen && !document.hidden);
    new IntersectionObserver((entries) => {
      onScreen = entries[entries.length - 1].isIntersecting;
      showVisibility();
    }).observe(chartsPanel);
    document.addEventListener("visibilitychange", showVisibility);
    speed.addEventListener("change", () => player.setSpeed(Number(speed.value)));
    this.scrub.addEventListener("input", () => {
      player.pause();
      player.seek((Number(this.scrub.value) / 1000) * player.duration);
    });
  }

  /** The run to animate: `duration` seconds (0: nothing to play). */
  setDuration(duration) {
    this.player.setDuration(duration);
    this.showPlayable();
    this.showClock(this.player.time);
  }

  /** A run of length zero (at rest at the origin) has nothing to play. */
  showPlayable() {
    const idle = !(this.player.duration > 0);
    this.playButton.disabled = idle;
    this.scrub.disabled = idle;
  }

  showClock(time) {
    const duration = this.player.duration;
    this.clock.textContent = duration > 0 ? `t = ${fixed3(time)} s of ${fixed3(duration)} s` : "at rest: nothing to play";
    this.scrub.value = String(duration > 0 ? Math.round((time / duration) * 1000) : 0);
    this.scrub.setAttribute("aria-valuetext", `${fixed3(time)} seconds`);
  }
}
