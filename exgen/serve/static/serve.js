// exgen serve: with JavaScript, the preview follows typing and Check answers without a reload.
// Without it the same forms post to the server (Preview and Check buttons).
"use strict";
(function () {
  const token = document.querySelector('meta[name="csrf-token"]').content;

  async function call(form, action, answer) {
    const response = await fetch(form.getAttribute("action").replace(/\/answer$/, "/api/" + action), {
      method: "POST", credentials: "same-origin",
      headers: {"Content-Type": "application/json", "X-CSRF-Token": token},
      body: JSON.stringify({question: form.dataset.question, answer: answer}),
    });
    return [response.ok, await response.json()];
  }

  function say(box, text, kind) {
    box.textContent = "";
    const p = document.createElement("p");
    p.className = kind;
    p.textContent = text;
    box.appendChild(p);
  }

  for (const form of document.querySelectorAll("form.answer")) {
    const field = form.querySelector(".field");
    const preview = form.querySelector("output.preview");
    const verdict = form.querySelector(".verdict");
    let timer = null, asked = 0;

    async function showPreview() {
      const mine = ++asked;
      if (!field.value.trim()) { preview.textContent = ""; return; }
      const [ok, data] = await call(form, "preview", field.value);
      if (mine !== asked) return;  // a newer keystroke has its own preview coming
      preview.textContent = ok ? (data.readable ? data.understood : data.message) : data.error;
    }

    field.addEventListener("input", function () {
      clearTimeout(timer);
      timer = setTimeout(showPreview, 250);
    });

    form.addEventListener("submit", async function (event) {
      event.preventDefault();
      const action = event.submitter ? event.submitter.value : "check";
      if (action === "preview") { await showPreview(); return; }
      const [ok, data] = await call(form, "check", field.value);
      if (!ok) { say(verdict, data.error, "message refused"); return; }
      const p = document.createElement("p");
      p.className = "outcome " + data.outcome;
      const strong = document.createElement("strong");
      strong.textContent = data.label;
      p.appendChild(strong);
      p.appendChild(document.createTextNode(" " + data.feedback));
      verdict.textContent = "";
      verdict.appendChild(p);
      const list = form.querySelector(".attempts ol");
      const item = document.createElement("li");
      item.className = data.outcome;
      const code = document.createElement("code");
      code.textContent = field.value;
      item.appendChild(code);
      item.appendChild(document.createTextNode(" — " + strong.textContent + ": " + data.feedback));
      list.appendChild(item);
      const details = form.querySelector(".attempts");
      details.open = true;
      details.querySelector("summary").textContent = data.attempts;
    });
  }
  document.documentElement.dataset.live = "yes";  // the forms are handled here from now on
})();
