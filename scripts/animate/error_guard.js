/* IAC animation player, loaded first: every script error, unhandled promise rejection and
   console.error is written into the page (the error box, data-status="error" on the body,
   a document.title starting with "ERROR") so that a headless browser test sees it. */
(function () {
  "use strict";

  const messages = [];

  /// Shows the messages once the error box exists (errors may come before it is parsed).
  function show() {
    if (document.body) document.body.dataset.status = "error";
    const box = document.getElementById("error-box");
    if (!box) {
      document.addEventListener("DOMContentLoaded", show, { once: true });
      return;
    }
    box.hidden = false;
    box.textContent = messages.join("\n");
  }

  function report(message) {
    messages.push(message);
    document.title = "ERROR: " + messages[0];
    show();
  }

  function where(event) {
    return event.filename ? " (" + event.filename.split("/").pop() + ":" + event.lineno + ")" : "";
  }

  window.iacReportError = report;
  window.addEventListener("error", function (event) {
    report(String(event.message || event.error) + where(event));
  });
  window.addEventListener("unhandledrejection", function (event) {
    report("unhandled promise rejection: " + String(event.reason));
  });
  const consoleError = console.error.bind(console);
  console.error = function () {
    consoleError.apply(null, arguments);
    report("console.error: " + Array.prototype.join.call(arguments, " "));
  };
})();
