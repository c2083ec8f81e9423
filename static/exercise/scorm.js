// scorm.js — the SCORM 1.2 glue of an exercise's package (GET /exercise/scorm.zip puts this file
// in the zip as it is, beside an index.html whose <body data-play="https://host/exercise/play?e=…">
// loads it). It finds the LMS's API object up the window chain, starts the session, frames the
// play page for the learner (cmi.core.student_id, so each student gets their own problem), and
// on the play page's bangbang:score message records the score (as a percentage) and passed (full
// marks) or failed,
// then commits. It finishes the session when the page goes away.
//
// A classic script, not a module: an LMS may serve the package from anywhere, under any policy.
(function () {
  "use strict";

  /** The SCORM 1.2 API object: the nearest window up the parent chain (then the opener's) that
   *  has one, as the SCORM 1.2 run-time environment describes the search. */
  function findApi(start) {
    let win = start;
    for (let hops = 0; win && hops < 10; hops += 1) {
      try {
        if (win.API) return win.API;
      } catch {
        // A window of another origin cannot be read: the search goes on above it.
      }
      if (win.parent === win) break;
      win = win.parent;
    }
    return start.opener && start.opener !== start ? findApi(start.opener) : null;
  }

  /** The play page's address for the learner `learner` (none: the page draws a problem). */
  function playAddress(play, learner) {
    const url = new URL(play, window.location.href);
    if (learner) url.searchParams.set("learner", learner);
    return url;
  }

  function say(text) {
    const note = document.createElement("p");
    note.setAttribute("role", "status");
    note.textContent = text;
    Object.assign(note.style, { margin: "0", padding: "6px 10px", font: "14px system-ui, sans-serif" });
    document.body.prepend(note);
  }

  function start() {
    const play = document.body.dataset.play;
    if (!play) {
      say("This package names no exercise (the body's data-play is missing).");
      return;
    }
    const api = findApi(window);
    let started = false;
    if (api) started = String(api.LMSInitialize("")) === "true";
    if (!started) say("No learning platform answered: the score will not be recorded.");
    const learner = started ? String(api.LMSGetValue("cmi.core.student_id") || "") : "";

    const url = playAddress(play, learner);
    const frame = document.createElement("iframe");
    frame.src = url.href;
    frame.title = document.title || "Exercise";
    frame.setAttribute("allow", "fullscreen");
    Object.assign(document.documentElement.style, { height: "100%" });
    Object.assign(document.body.style, { margin: "0", height: "100%", display: "flex", flexDirection: "column" });
    Object.assign(frame.style, { flex: "1 1 auto", width: "100%", minHeight: "0", border: "0", display: "block" });
    document.body.append(frame);

    window.addEventListener("message", (event) => {
      if (event.source !== frame.contentWindow || event.origin !== url.origin) return;
      const message = event.data;
      if (!started || typeof message !== "object" || message === null || message.type !== "bangbang:score") return;
      const score = message.statement && message.statement.result && message.statement.result.score;
      if (!score || !Number.isFinite(score.raw) || !Number.isFinite(score.max)) return;
      // As a percentage: SCORM 1.2 bounds a raw score to 0…100, and the manifest's mastery
      // score (100, full marks), which an LMS compares the raw score with, is one too.
      const percent = score.max > 0 ? Math.round((10000 * score.raw) / score.max) / 100 : 0;
      api.LMSSetValue("cmi.core.score.raw", String(percent));
      api.LMSSetValue("cmi.core.score.min", "0");
      api.LMSSetValue("cmi.core.score.max", "100");
      api.LMSSetValue("cmi.core.lesson_status", score.raw >= score.max ? "passed" : "failed");
      api.LMSCommit("");
    });

    let finished = false;
    window.addEventListener("pagehide", () => {
      if (!started || finished) return;
      finished = true;
      api.LMSFinish("");
    });
  }

  if (document.body) start();
  else document.addEventListener("DOMContentLoaded", start);
})();
