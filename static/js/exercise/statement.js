// exercise/statement.js — the message the play page posts to the page that frames it after a
// check (the contract's `bangbang:score`): an xAPI-shaped statement (the verb "answered", the
// exercise as its object, the score as its result) and the server's signed receipt, so that a
// host page (a course page, an H5P wrapper, the SCORM package's scorm.js) can record it. Pure.

export const ANSWERED = "http://adlnet.gov/expapi/verbs/answered";

/**
 * The bangbang:score message for a /exercise/check answer `checked`, the play page's address
 * `url`, the exercise's `title` and the `answers` sent.
 */
export function scoreMessage({ checked, url, title, answers }) {
  const { score, max, scaled } = checked;
  return {
    type: "bangbang:score",
    statement: {
      verb: { id: ANSWERED, display: { "en-US": "answered" } },
      object: {
        id: url,
        objectType: "Activity",
        definition: { name: { "en-US": title } },
      },
      result: {
        score: { raw: score, min: 0, max, scaled },
        success: score === max,
        response: JSON.stringify(answers),
      },
    },
    receipt: checked.receipt,
  };
}
