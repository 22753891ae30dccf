// Widget state in a link (?<id>.<param>=<value>, #<id>) and each widget's Copy link control.
// Python (widgets.url_state, in the worker) reads the address and writes a widget's link; this
// file only carries them. Nothing from the address is inserted as HTML or evaluated: whatever
// of it is shown is set as text. The address bar is never rewritten.
// Loaded with defer, so it has run before the runtime (async) attaches the page's widgets.
(() => {
  const query = location.search;
  let parsed = null; // one Python call for every widget of the page

  function parseOnce(engine) {
    const widgets = Object.fromEntries(
      [...document.querySelectorAll("[data-widget][id]")].map((root) => [root.id, root.dataset.widget]));
    parsed ||= engine.linkState("parse", [query, widgets]);
    return parsed;
  }

  // A link's refusal, in the page's language, naming the parameter (and its value, as text).
  function refusal(msg, error) {
    return msg[`link-${error.code}`].replace(/\{(param|value)\}/g, (_, key) => error[key]);
  }

  function attach(view) {
    const { root, msg } = view;
    const home = view.params(); // the state the page was built with: a link holds what differs
    const prefix = `${root.id}.`;
    const link = {
      pending: [...new URLSearchParams(query).keys()].some((key) => key.startsWith(prefix)),
      // Once Python is live: the link's parameters into the controls, its refusals on screen.
      async load() {
        if (!link.pending) return;
        link.pending = false;
        view.showMessage("");
        const all = await parseOnce(view.engine);
        if (all.error) {
          const words = msg[`link-${all.error.code}`];
          view.showMessage(words ? words.replace("{max}", all.error.max) : `${msg["error-refused"]} (${all.error.code})`);
          return;
        }
        const mine = all[root.id];
        if (!mine) return;
        view.load(mine.params);
        view.showMessage(mine.errors.map((error) => refusal(msg, error)).join(" "));
      },
    };
    // Until Python is live the widget shows its prerendered state: it says the link's is coming.
    if (link.pending) view.showMessage(msg["status-linked"]);

    const copyLink = root.querySelector('[data-role="copy-link"]');
    const linkNote = root.querySelector('[data-role="link-note"]');
    const linkURL = root.querySelector('[data-role="link-url"]');
    copyLink.hidden = false; // without this script it could do nothing, so the page hides it
    for (const nav of root.querySelectorAll(".gl-code > .md-code__nav")) nav.hidden = false; // the same for copying the code
    copyLink.addEventListener("click", async () => {
      const url = new URL(location.href);
      url.hash = root.id;
      // Before Python is live the widget shows the address's state, so the address is the link.
      if (root.dataset.state === "ready") {
        const search = await view.engine.linkState("link", [root.id, view.name, view.params(), home]).catch(() => null);
        if (typeof search === "string") url.search = search;
      }
      try {
        if (typeof ClipboardItem === "function") {
          // Pasted where HTML is kept (a document, a mail), the link is titled by the widget and its page.
          const named = root.querySelector(".gl-title") || root.querySelector("figcaption > strong");
          const anchor = Object.assign(document.createElement("a"), {
            href: url.href, textContent: [named?.textContent.replace(/[.。]$/, ""), document.title].filter(Boolean).join(" · ")});
          await navigator.clipboard.write([new ClipboardItem({
            "text/plain": new Blob([url.href], {type: "text/plain"}),
            "text/html": new Blob([anchor.outerHTML], {type: "text/html"})})]);
        } else await navigator.clipboard.writeText(url.href);
        linkNote.textContent = msg["link-copied"];
      } catch { // no clipboard (an insecure page, a refused permission): the reader copies it
        linkNote.textContent = msg["link-manual"];
      }
      linkURL.textContent = url.href;
    });

    return link;
  }

  window.gimbalState = { attach };
})();
