// The platform's postMessage storage (LTI Client Side postMessage Storage), for browsers that
// block the tool's cookie in the platform's frame. The page (written by /lti/login or
// /lti/launch) says what to do in its body's data attributes: "put" stores the login's nonce
// under data-key in the frame data-target of the platform (data-origin), then goes to
// data-next; "get" reads it back and posts the launch again with it. Without an answer in
// time it goes on all the same, and the server decides.
(function () {
  "use strict";
  const data = document.body.dataset;
  const put = data.storage === "put";
  const subject = put ? "lti.put_data" : "lti.get_data";
  const id = `bangbang-${Date.now()}-${Math.random().toString(36).slice(2)}`;
  const frame = data.target === "_parent" ? window.parent : window.parent.frames[data.target] || window.parent;
  let done = false;

  function finish(value) {
    if (done) return;
    done = true;
    if (put) {
      window.location.replace(data.next);
      return;
    }
    const form = document.querySelector("form");
    form.elements.lti_storage_nonce.value = typeof value === "string" ? value : "";
    form.submit();
  }

  window.addEventListener("message", (event) => {
    const answer = event.data;
    if (event.origin !== data.origin || !answer || answer.message_id !== id) return;
    if (answer.subject !== `${subject}.response`) return;
    finish(answer.value);
  });
  const message = { subject, message_id: id, key: data.key };
  if (put) message.value = data.value;
  if (frame && frame !== window) frame.postMessage(message, data.origin);
  window.setTimeout(() => finish(null), frame && frame !== window ? 3000 : 0);
})();
