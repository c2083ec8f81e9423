// Sends the deep-linking response to the learning platform as soon as the page loads: the
// form's button does the same when scripts are off.
document.getElementById("deep-link")?.submit();
