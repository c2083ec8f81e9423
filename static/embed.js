// embed.js — put the bangbang simulator in any page, and follow what the student does:
//
//   <div id="simulator"></div>
//   <script src="https://bangbang.example/embed.js"></script>
//   <script>
//     const simulator = BangBang.mount(document.getElementById("simulator"), { x0: 8, v0: 2, u_max: 3 });
//     simulator.on("state", ({ params, solution }) => console.log(params, solution.t_final));
//     simulator.on("error", ({ parameter, detail }) => console.warn(parameter, detail));
//     simulator.set({ u_max: 5 });
//
//     // An exercise (a teacher's code from /exercise/new), each student their own problem:
//     const exercise = BangBang.exercise(document.getElementById("homework"), "CODE", { learner: "s123" });
//     exercise.on("score", ({ statement, receipt }) => console.log(statement.result.score.raw, receipt));
//   </script>
//
// mount() adds an <iframe> of /embed (from the server this script came from) and speaks the
// embed's postMessage protocol with it (see the README): "state" after every answered change,
// "error" for a refused set, "ready" once, "resize" with the content height. Messages from
// any other window or origin are ignored. exercise() frames /exercise/play for an exercise's code
// (with a learner or a seed, else the page draws a seed) and reports "score" after each check:
// the play page's bangbang:score message, { statement (xAPI-shaped), receipt }.
(function () {
  "use strict";

  const script = document.currentScript;
  const ORIGIN = script && script.src ? new URL(script.src).origin : window.location.origin;
  const EVENTS = {
    "bangbang:ready": "ready", "bangbang:state": "state", "bangbang:error": "error",
    "bangbang:score": "score", "lti.frameResize": "resize",
  };

  /** `path` with the query of `params` (null and undefined values left out). */
  function address(path, params) {
    const query = new URLSearchParams();
    for (const [name, value] of Object.entries(params)) {
      if (value !== null && value !== undefined) query.set(name, String(value));
    }
    return `${ORIGIN}${path}${query.size > 0 ? `?${query}` : ""}`;
  }

  function mount(element, params = {}, options = {}) {
    return framed(element, address("/embed", params), options.title || "Time-optimal control of the double integrator", options);
  }

  /** An exercise's play page for the code `code`; options.learner (or options.seed) picks the
   *  student's problem. */
  function exercise(element, code, options = {}) {
    const src = address("/exercise/play", { e: code, learner: options.learner, seed: options.seed });
    return framed(element, src, options.title || "An exercise in time-optimal control", options);
  }

  function framed(element, src, title, options) {
    const frame = document.createElement("iframe");
    frame.src = src;
    frame.title = title;
    frame.width = String(options.width || 800);
    frame.height = String(options.height || 600);
    frame.setAttribute("frameborder", "0");
    element.append(frame);

    const handlers = { ready: [], state: [], error: [], resize: [], score: [] };
    const waiting = [];
    let ready = false;

    const send = (message) => {
      if (ready && frame.contentWindow) frame.contentWindow.postMessage(message, ORIGIN);
      else waiting.push(message);
    };

    window.addEventListener("message", (event) => {
      if (event.source !== frame.contentWindow || event.origin !== ORIGIN) return;
      const message = event.data;
      if (typeof message !== "object" || message === null) return;
      const name = EVENTS[message.type];
      if (!name) return;
      if (name === "ready") {
        ready = true;
        for (const queued of waiting.splice(0)) send(queued);
      }
      const { type, ...detail } = message;
      for (const handler of handlers[name]) handler(detail);
    });

    return {
      element: frame,
      /** Calls fn(detail) on "state" ({params, solution}), "error" ({parameter, detail}),
       *  "ready" ({}), "resize" ({height}) or, from an exercise, "score" ({statement, receipt}). */
      on(event, fn) {
        if (!handlers[event]) throw new Error(`BangBang: no event "${event}"; there are: ${Object.keys(handlers).join(", ")}`);
        handlers[event].push(fn);
        return this;
      },
      /** Changes the parameters as if the student had (the others are kept). */
      set(next) {
        send({ type: "bangbang:set", params: next });
        return this;
      },
      /** Asks for a "state" event with the current parameters and solution. */
      get() {
        send({ type: "bangbang:get" });
        return this;
      },
    };
  }

  window.BangBang = Object.freeze({ mount, exercise });
})();
