// api.js — the page's only door to the bangbang JSON API (same origin; GET, and POST for a batch).
//
// The front end's modules, each of one job, are mapped in the README ("The front end").

/** An answer from the API that is not a solution: a problem+json body, or no answer at all. */
export class ApiError extends Error {
  /**
   * @param {string} detail  human-readable explanation, shown to the user
   * @param {string|null} parameter  the query parameter at fault, when the API names one
   * @param {number} status  HTTP status, 0 when the server could not be reached
   */
  constructor(detail, parameter, status) {
    super(detail);
    this.name = "ApiError";
    this.detail = detail;
    this.parameter = parameter;
    this.status = status;
  }
}

const TIMEOUT_MS = 10000;
const FRAME_FALLBACK_MS = 100;

function query(params) {
  const search = new URLSearchParams();
  for (const [key, value] of Object.entries(params)) search.set(key, String(value));
  return search.toString();
}

async function getJson(path, params) {
  return answerOf(() => fetch(`${path}?${query(params)}`, {
    headers: { Accept: "application/json, application/problem+json" },
    signal: AbortSignal.timeout(TIMEOUT_MS),
  }));
}

async function postJson(path, body) {
  return answerOf(() => fetch(path, {
    method: "POST",
    headers: { Accept: "application/json, application/problem+json", "Content-Type": "application/json" },
    body: JSON.stringify(body),
    signal: AbortSignal.timeout(TIMEOUT_MS),
  }));
}

/** The JSON of a successful answer, or an ApiError from the problem+json of any other. */
async function answerOf(send) {
  let response;
  try {
    response = await send();
  } catch {
    throw new ApiError("The server could not be reached. Check that it is running, then try again.", null, 0);
  }
  if (response.ok) return response.json();

  let problem = null;
  try {
    problem = await response.json();
  } catch {
    // A body that is not JSON still gets a message below.
  }
  const detail = problem && typeof problem.detail === "string" ? problem.detail
    : problem && typeof problem.title === "string" ? problem.title
    : `The server answered ${response.status} ${response.statusText}.`;
  const parameter = problem && typeof problem.parameter === "string" ? problem.parameter : null;
  throw new ApiError(detail, parameter, response.status);
}

/** GET /<key>/<operation> of a model of js/page/models.js (its key; "" for the double
 *  integrator, whose operations are /solve and /trajectory): the answer's JSON. A model's page
 *  says which parameters it adds (a trajectory's samples, a solve's curve). */
export function fetchModel(key, operation, params) {
  return getJson(`${key ? `/${key}` : ""}/${operation}`, params);
}

/** GET /solve: the double integrator's solution, with its arcs (and, with curve: true, the
 *  switching curve's). */
export function fetchSolution(params) {
  return fetchModel("", "solve", params);
}

/** A model's trajectory with certificate=true: { solution (with certificate or
 *  certificate_reason), t, …, lambda_…, sigma, sigma_curve }, with the fewest samples, since σ
 *  is drawn from sigma_curve. */
export function fetchCertificate(key, params) {
  return fetchModel(key, "trajectory", { ...params, certificate: true, samples: 2 });
}

/** GET /field: the time to go over a grid, { x, v, t_final, t_min, t_max, isochrones }. */
export function fetchField(params) {
  return getJson("/field", params);
}

/** GET /compare: { t_min, duration, schedules: { time_optimal, min_fuel, min_energy } }. */
export function fetchComparison(params) {
  return getJson("/compare", params);
}

/** POST /solve/batch: { results: [{ index, ok, solution | error }], errors }. */
export function fetchBatch(items) {
  return postJson("/solve/batch", { items });
}

/** GET /simulate: { controller, t, x, v, u, metrics }. */
export function fetchSimulation(params, samples = 1500) {
  return getJson("/simulate", { ...params, samples });
}

/**
 * Live updates for a stream of parameter changes (a slider being dragged).
 *
 * submit() may be called any number of times per frame. The first change goes out at once;
 * later ones are coalesced so that at most one request starts per animation frame and at most
 * one is in flight, and only the newest parameters are sent. An answer is handed to onAnswer
 * only if it is newer than the last one shown, so an old answer never overwrites a newer one.
 */
export class LatestOnly {
  #send;
  #onAnswer;
  #onError;
  #pending = null;
  #inFlight = false;
  #sentThisFrame = false;
  #frame = 0;
  #timer = 0;
  #sent = 0;
  #shown = 0;

  constructor(send, onAnswer, onError) {
    this.#send = send;
    this.#onAnswer = onAnswer;
    this.#onError = onError;
  }

  submit(params) {
    this.#pending = params;
    this.#pump();
  }

  #pump() {
    if (this.#inFlight || this.#pending === null) return;
    if (this.#sentThisFrame) {
      this.#awaitFrame();
      return;
    }
    const params = this.#pending;
    this.#pending = null;
    const id = ++this.#sent;
    this.#inFlight = true;
    this.#sentThisFrame = true;
    this.#awaitFrame();
    this.#send(params)
      .then(
        (answer) => {
          if (id > this.#shown) {
            this.#shown = id;
            this.#onAnswer(answer, params);
          }
        },
        (error) => {
          if (id > this.#shown) {
            this.#shown = id;
            this.#onError(error, params);
          }
        },
      )
      .finally(() => {
        this.#inFlight = false;
        this.#pump();
      });
  }

  /** The next frame allows the next request. A timer stands in when no frames come (a
   *  background tab, a headless renderer), so the newest parameters are still sent. */
  #awaitFrame() {
    if (this.#frame) return;
    const next = () => {
      cancelAnimationFrame(this.#frame);
      clearTimeout(this.#timer);
      this.#frame = 0;
      this.#sentThisFrame = false;
      this.#pump();
    };
    this.#frame = requestAnimationFrame(next);
    this.#timer = setTimeout(next, FRAME_FALLBACK_MS);
  }
}

// The exercises: a definition's code, a student's problem and the check of their answers. None of
// these reveals an answer before the check: the play page calls only exerciseModels,
// exerciseProblem and checkExercise until then. A student is `{ seed }`, `{ learner }` or, in an
// LTI launch, `{ session }` (which names the exercise too, so `e` is then null).

/** The exercise's code and the student, as the API takes them (without a null code). */
function studentOf(e, who) {
  return e ? { e, ...who } : { ...who };
}

/** GET /exercise/models: [{ model, name, operation, page, parts: [{ ask, kind, label, unit }] }]. */
export function fetchExerciseModels() {
  return getJson("/exercise/models", {});
}

/** GET /exercise/problem: { model, title, params, ask, parts, tolerance, seed } for the code
 *  `e` and `{ seed }` or `{ learner }`, or for `{ session }`. */
export function fetchExerciseProblem(e, who) {
  return getJson("/exercise/problem", studentOf(e, who));
}

/** POST /exercise: { code, url, embed, scorm } for a definition (422 naming the field at fault). */
export function createExercise(definition) {
  return postJson("/exercise", definition);
}

/** POST /exercise/check: { score, max, scaled, parts: [{ ask, correct, expected, given,
 *  feedback }], receipt, seed, model, params }. */
export function checkExercise(e, who, answers) {
  return postJson("/exercise/check", { ...studentOf(e, who), answers });
}
