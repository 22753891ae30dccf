// Widget runtime: moves data between the page's widgets and one Pyodide worker.
// All math, formatting and SVG geometry come from Python; this file only copies them in.
// Loaded async from <head>, and only on pages with widgets (hooks/widget_shortcodes.py): the
// worker boots while the page is still parsed, and the widgets join it once the DOM is ready.
(() => {
  const here = document.currentScript.src;
  const BOOT_TIMEOUT_MS = 60000;
  // A call takes milliseconds; one unanswered this long means the worker died without a word.
  const CALL_TIMEOUT_MS = 10000;
  const ORBIT_DEG_PER_PX = 0.6;
  const ORBIT_KEY_STEP = 5;
  // An arrow key on the object drags it this many SVG pixels from its centre (about 5°).
  const ARCBALL_KEY_PX = 12;
  // A finger turns a figure only once its drag is clearly sideways: a vertical swipe scrolls the
  // page (touch-action: pan-y), which the browser takes over with a pointercancel.
  const TOUCH_SLOP_PX = 8;
  const sideways = (press, e) => {
    if (press.type !== "touch" || press.turning) return true;
    const dx = e.clientX - press.x, dy = e.clientY - press.y;
    if (Math.hypot(dx, dy) < TOUCH_SLOP_PX || Math.abs(dy) >= Math.abs(dx)) return false;
    return (press.turning = true);
  };
  const ANIMATION_MS = 700;
  // A typed number is judged once the reader pauses (or presses Enter, or leaves the field), so
  // that 181 does not apply 18 on the way to being refused.
  const TYPING_PAUSE_MS = 400;
  const REDUCED_MOTION = window.matchMedia("(prefers-reduced-motion: reduce)");
  // Anything but digits (ASCII or full-width), a sign, a dot, a decimal comma or an exponent.
  const NOT_NUMERIC = /[^0-9\uFF10-\uFF19+\-.,\uFF0CeE]/;
  // A comma, ASCII or full-width, is the decimal separator of many readers: "1,5" means 1.5.
  const DECIMAL_COMMA = /[,\uFF0C]/g;

  // A browser that asks to save data (a phone on mobile data, say) downloads no Python until the
  // reader touches a widget; the <head> script started no worker either (widget_shortcodes.py).
  const SAVE_DATA = Boolean(navigator.connection && navigator.connection.saveData);
  const TOUCHES = ["pointerdown", "keydown", "focusin", "input", "change"];

  // One worker per page; every widget shares it, and the page's one status tells its state.
  class Engine {
    constructor() {
      this.box = null;
      this.views = [];
      this.calls = new Map();
      this.nextId = 1;
      this.state = "loading";
    }

    // Under Save-Data: the widgets stay static, and the first touch of one starts Python.
    wait() {
      this.setState("idle");
      const wake = () => {
        for (const type of TOUCHES) document.removeEventListener(type, wakeOnWidget, true);
        if (this.state === "idle") this.start();
      };
      const wakeOnWidget = (event) => {
        if (event.target instanceof Element && event.target.closest("[data-widget]")) wake();
      };
      for (const type of TOUCHES) document.addEventListener(type, wakeOnWidget, true);
    }

    start() {
      if (typeof WebAssembly !== "object") {
        this.setState("error", "error-nowasm", "");
        return;
      }
      this.setState("loading");
      // The first worker was started by the page's <head> (hooks/widget_shortcodes.py), which
      // kept what it said until now; a restart makes a new one. Either boots by itself.
      const early = window.gimbalWorker;
      window.gimbalWorker = null;
      const worker = early ? early.worker : new Worker(new URL("worker.js", here));
      this.worker = worker;
      worker.onmessage = ({ data }) => this.receive(data);
      worker.onerror = (event) => {
        event.preventDefault();
        this.fail(this.state === "ready" ? "error-crash" : "error-load", event.message);
      };
      this.timer = setTimeout(() => this.fail("error-timeout", ""), BOOT_TIMEOUT_MS);
      for (const event of early ? early.said : []) worker[`on${event.type}`](event);
    }

    receive(msg) {
      if (msg.type === "ready") {
        clearTimeout(this.timer);
        this.setState("ready");
      } else if (msg.type === "boot-error") {
        this.fail("error-load", msg.detail);
      } else if (msg.type === "result" && this.calls.has(msg.id)) {
        this.calls.get(msg.id).resolve(msg.data);
        this.calls.delete(msg.id);
        this.watch();
      }
    }

    call(name, params) {
      return this.post({ type: "call", name, params });
    }

    // widgets.url_state's `fn` ("parse" or "link"), for a link's state (state.js).
    linkState(fn, args) {
      return this.post({ type: "state", fn, args });
    }

    post(message) {
      const id = this.nextId++;
      return new Promise((resolve, reject) => {
        this.calls.set(id, { resolve, reject });
        if (this.calls.size === 1) this.watch();
        this.worker.postMessage({ ...message, id });
      });
    }

    // The worker is taken for dead when it answers nothing for CALL_TIMEOUT_MS while calls wait.
    // Not per call: calls queue in the worker, and on a slow device the last of a page's first
    // calls can come back later than that although every answer came in good time.
    watch() {
      clearTimeout(this.callTimer);
      this.callTimer = this.calls.size ? setTimeout(() => this.fail("error-crash", ""), CALL_TIMEOUT_MS) : null;
    }

    fail(reason, detail) {
      clearTimeout(this.timer);
      clearTimeout(this.callTimer);
      if (this.worker) this.worker.terminate();
      this.worker = null;
      for (const pending of this.calls.values()) pending.reject(new Error(reason));
      this.calls.clear();
      this.setState("error", reason, detail);
    }

    setState(state, reason, detail) {
      Object.assign(this, { state, reason, detail });
      if (this.box) this.showState();
      for (const view of this.views) view.engineState(state);
    }

    // The page's status (hooks/widget_shortcodes.py puts it before the first widget), found once
    // the DOM is parsed: from then on it says where the boot stands.
    attachStatus(box) {
      this.box = box;
      this.msg = JSON.parse(box.dataset.messages);
      this.status = box.querySelector('[data-role="status"]');
      this.retry = box.querySelector('[data-role="retry"]');
      this.retry.addEventListener("click", () => this.start());
      this.showState();
    }

    showState() {
      const { state, reason, detail } = this;
      const why = state === "error" ? ` ${this.msg[reason] || ""}${detail ? ` (${detail})` : ""}` : "";
      this.box.dataset.state = state === "idle" ? "static" : state;
      this.status.textContent = `${this.msg[state === "idle" ? "status-save-data" : `status-${state}`]}${why}`;
      // Folded to a dot once live: a pointer resting on it is told what it is.
      this.box.title = state === "ready" ? this.status.textContent : "";
      this.retry.hidden = state !== "error" || reason === "error-nowasm";
    }

    // A widget that arrives after the boot began is told where the boot stands.
    attach(view) {
      this.views.push(view);
      view.engineState(this.state, this.reason, this.detail);
    }
  }

  // One widget root: its controls, its live text, matrices and figure.
  class View {
    constructor(root, engine) {
      this.root = root;
      this.engine = engine;
      this.name = root.dataset.widget;
      this.msg = JSON.parse(root.dataset.messages);
      this.message = root.querySelector('[data-role="message"]');
      this.cameraHome = { az: Number(root.dataset.az), el: Number(root.dataset.el) };
      this.camera = { ...this.cameraHome };
      this.values = {};
      this.invalid = new Set();
      this.sticky = new Set();
      this.wanted = null;
      this.gesture = null;
      this.busy = false;
      this.lang = document.documentElement.lang;
      this.index();
      this.bind();
      // The state from the page's link and the copy controls (state.js), when that script is there.
      this.link = window.gimbalState ? window.gimbalState.attach(this) : null;
    }

    // Element lookups done once, so an update only writes.
    index() {
      const group = (attr) => {
        const map = new Map();
        for (const el of this.root.querySelectorAll(`[${attr}]`)) {
          const key = el.getAttribute(attr);
          if (!map.has(key)) map.set(key, []);
          map.get(key).push(el);
        }
        return map;
      };
      this.texts = group("data-text");
      this.svgs = group("data-svg");
      this.attrs = group("data-attrs");
      this.says = group("data-say");
      this.codes = group("data-code");
      this.snippets = group("data-snippet"); // a widget with one program per library (conventions)
      this.valuetexts = group("data-valuetext"); // a slider whose valuetext is one of the says
      this.cells = new Map(
        [...this.root.querySelectorAll("[data-matrix]")].map((m) => [m.dataset.matrix, [...m.querySelectorAll("[data-cell]")]]),
      );
      this.selects = [...this.root.querySelectorAll("select[name]")];
      this.angles = [...this.root.querySelectorAll('input[type="range"]')].map((range) => {
        const number = this.root.querySelector(`input[type="number"][name="${range.name}"]`);
        this.values[range.name] = Number((number || range).value);
        return { range, number, lo: Number(range.min), hi: Number(range.max) };
      });
      // A number field with no slider (a quaternion's component) checks against its own limits.
      for (const number of this.root.querySelectorAll('input[type="number"]')) {
        if (this.angles.some((a) => a.number === number)) continue;
        this.values[number.name] = Number(number.value);
        this.angles.push({ range: null, number, lo: Number(number.min), hi: Number(number.max) });
      }
      // A parameter animated from 0 to 1 whenever one of the named controls changes.
      this.animated = this.root.dataset.animate || null;
      this.animateOn = new Set((this.root.dataset.animateOn || "").split(" ").filter(Boolean));
      if (this.animated) this.values[this.animated] = 1;
    }

    bind() {
      for (const select of this.selects) select.addEventListener("change", () => this.request());
      // A focused slider speaks its own valuetext: the live region that shows the same sentence
      // is silent meanwhile, so that a screen reader does not say each step twice.
      for (const [key, sliders] of this.valuetexts) {
        const regions = (this.says.get(key) || []).map((el) => el.closest("[aria-live]")).filter(Boolean);
        for (const slider of sliders) {
          slider.addEventListener("focus", () => regions.forEach((r) => r.setAttribute("aria-live", "off")));
          slider.addEventListener("blur", () => regions.forEach((r) => r.setAttribute("aria-live", "polite")));
        }
      }
      for (const angle of this.angles) {
        angle.range?.addEventListener("input", () => {
          if (angle.number) angle.number.value = angle.range.value;
          this.accept(angle, Number(angle.range.value));
        });
        if (!angle.number) continue;
        angle.number.addEventListener("keydown", (e) => {
          if (e.key.length === 1 && !e.ctrlKey && !e.metaKey) this.screen(angle, e, e.key);
        });
        angle.number.addEventListener("beforeinput", (e) => this.screen(angle, e, e.data));
        angle.number.addEventListener("input", () => this.typed(angle));
        angle.number.addEventListener("change", () => { if (angle.pause) this.judgeTyped(angle); }); // Enter, a spin button
        angle.number.addEventListener("blur", () => {
          // Leaving the field judges what it holds and ends a refused key's notice.
          if (this.sticky.delete(angle.number.name) || angle.pause) this.judgeTyped(angle);
        });
      }
      this.nudges = [...this.root.querySelectorAll("[data-nudge]")].map((button) => {
        const deltas = JSON.parse(button.dataset.nudge);
        // aria-disabled, not disabled: a button pressed to its end keeps the keyboard focus.
        button.addEventListener("click", () => { if (button.getAttribute("aria-disabled") !== "true") this.nudge(deltas); });
        return { button, deltas };
      });
      this.markNudges();
      for (const button of this.root.querySelectorAll("[data-set]")) {
        button.addEventListener("click", () => this.nudge(JSON.parse(button.dataset.set), true));
      }
      this.bindObject();
      const orbits = [...this.root.querySelectorAll('[data-role="orbit"]')];
      this.hasCamera = orbits.length > 0;
      for (const svg of orbits) this.bindOrbit(svg);
      for (const reset of this.root.querySelectorAll('[data-role="reset-camera"]')) {
        reset.addEventListener("click", () => {
          this.camera = { ...this.cameraHome };
          this.request();
        });
      }
    }

    bindOrbit(svg) {
      let last = null;
      svg.addEventListener("pointerdown", (e) => {
        last = { x: e.clientX, y: e.clientY, type: e.pointerType };
        svg.setPointerCapture(e.pointerId);
      });
      svg.addEventListener("pointermove", (e) => {
        if (!last || !sideways(last, e)) return;
        this.orbit(-(e.clientX - last.x) * ORBIT_DEG_PER_PX, (e.clientY - last.y) * ORBIT_DEG_PER_PX);
        last = { ...last, x: e.clientX, y: e.clientY };
      });
      const end = () => { last = null; };
      svg.addEventListener("pointerup", end);
      svg.addEventListener("pointercancel", end);
      svg.addEventListener("keydown", (e) => {
        const step = { ArrowLeft: [ORBIT_KEY_STEP, 0], ArrowRight: [-ORBIT_KEY_STEP, 0], ArrowUp: [0, ORBIT_KEY_STEP], ArrowDown: [0, -ORBIT_KEY_STEP] }[e.key];
        if (!step) return;
        e.preventDefault();
        this.orbit(...step);
      });
    }

    // A button that moves some parameters by fixed amounts, e.g. one step on, or α up and β down;
    // `absolute`: sets them to those values (a preset).
    nudge(deltas, absolute = false) {
      for (const [name, delta] of Object.entries(deltas)) {
        const angle = this.angles.find((a) => a.range?.name === name);
        const value = Math.max(angle.lo, Math.min(angle.hi, absolute ? delta : this.values[name] + delta));
        if (value === this.values[name]) continue; // at its end: no replay of the same state
        angle.range.value = String(value);
        if (angle.number) angle.number.value = String(value);
        this.accept(angle, value);
      }
    }

    // Parameters from a link, already checked by Python: written into the controls and values.
    load(params) {
      for (const select of this.selects) if (select.name in params) select.value = params[select.name];
      for (const angle of this.angles) {
        const name = (angle.range || angle.number).name; // a quaternion's field has no slider
        const value = params[name];
        if (value === undefined) continue;
        if (angle.range) angle.range.value = String(value);
        if (angle.number) angle.number.value = String(value);
        if (angle.range && angle.number) this.speak(angle, value);
        this.values[name] = value;
      }
      if (this.animated && this.animated in params) this.values[this.animated] = params[this.animated];
      for (const key of ["az", "el"]) if (key in params) this.camera[key] = params[key];
      this.markNudges();
    }

    // A nudge that would move nothing (every parameter it moves is at that end) is disabled.
    markNudges() {
      for (const { button, deltas } of this.nudges) {
        const moves = Object.entries(deltas).some(([name, delta]) => {
          const angle = this.angles.find((a) => a.range?.name === name);
          return delta > 0 ? this.values[name] < angle.hi : this.values[name] > angle.lo;
        });
        if (moves) button.removeAttribute("aria-disabled");
        else button.setAttribute("aria-disabled", "true");
      }
    }

    orbit(dAz, dEl) {
      const az = this.camera.az + dAz;
      this.camera = {
        az: ((((az + 180) % 360) + 360) % 360) - 180,
        el: Math.max(-90, Math.min(90, this.camera.el + dEl)),
      };
      this.request();
    }

    // Chromium silently drops a comma ("12,5" would become 125) and letters, typed (a key with
    // no beforeinput) or pasted: a comma is put in as the decimal point it means, letters are
    // refused with a reason, before Chromium drops them.
    screen(angle, event, text) {
      if (!text) return;
      if (NOT_NUMERIC.test(text)) {
        event.preventDefault();
        // Keys typed after a refused one still apply; the reason stays until the text changes or the field is left.
        if (angle.pause) this.judgeTyped(angle); // the text before this key is judged first
        this.sticky.add(angle.number.name);
        this.showMessage(this.msg["input-bad"]);
        return;
      }
      const dotted = text.replace(DECIMAL_COMMA, ".");
      if (dotted === text) return;
      event.preventDefault();
      // Inserted at the caret (or over the selection) like the original text, with its input event.
      document.execCommand("insertText", false, dotted);
    }

    // The field's text changed: the message will follow the text as it is now, after a pause.
    typed(angle) {
      this.sticky.delete(angle.number.name);
      clearTimeout(angle.pause);
      angle.pause = setTimeout(() => this.judgeTyped(angle), TYPING_PAUSE_MS);
      this.root.setAttribute("aria-busy", "true"); // a new state is on its way
    }

    judgeTyped(angle) {
      clearTimeout(angle.pause);
      angle.pause = null;
      this.check(angle);
      if (!this.busy && !this.typing()) this.root.removeAttribute("aria-busy");
    }

    typing() {
      return this.angles.some((angle) => angle.pause);
    }

    // A typed angle: applied if it is a finite number in range, otherwise explained and ignored.
    check(angle) {
      const raw = angle.number.value;
      let problem = null;
      // The browser hides a text it cannot read from script ("--5", or "1e999", which overflows):
      // what is said must hold for a number too long to hold as well as for one mistyped.
      if (angle.number.validity.badInput) problem = this.msg["input-unreadable"];
      else if (raw.trim() === "") problem = this.msg[angle.number.dataset.sayEmpty || "input-empty"];
      else {
        const value = Number(raw);
        if (!Number.isFinite(value)) problem = this.msg["input-unreadable"];
        else if (value < angle.lo || value > angle.hi) {
          problem = this.msg[angle.number.dataset.sayRange || "input-range"].replace("{lo}", angle.lo).replace("{hi}", angle.hi);
        } else {
          if (angle.range) angle.range.value = String(value);
          this.accept(angle, value);
          return;
        }
      }
      this.reject(angle, problem);
    }

    reject(angle, problem) {
      this.invalid.add(angle.number.name);
      angle.number.setAttribute("aria-invalid", "true");
      this.showMessage(problem);
    }

    // A pair's slider says its value in words: degrees, or its own unit (data-spoken).
    speak(angle, value) {
      const words = this.msg[angle.range.dataset.spoken || "degrees-valuetext"];
      angle.range.setAttribute("aria-valuetext", words.replace("{value}", String(value)));
    }

    accept(angle, value) {
      const name = (angle.range || angle.number).name;
      this.values[name] = value;
      if (angle.range && angle.number) this.speak(angle, value);
      if (angle.number) angle.number.removeAttribute("aria-invalid");
      this.invalid.delete(name);
      this.markNudges();
      if (!this.invalid.size && !this.sticky.size) this.showMessage("");
      if (this.animateOn.has(name)) this.animate();
      else this.request();
    }

    // Runs the animated parameter from 0 to 1, one worker call per frame (latest wins).
    animate() {
      if (REDUCED_MOTION.matches) {
        this.values[this.animated] = 1;
        this.request();
        return;
      }
      const start = performance.now();
      const token = (this.animation = {});
      const frame = (now) => {
        if (this.animation !== token) return;
        // The first frame's timestamp can precede `start` (it is the frame's, not the call's).
        const t = Math.min(1, Math.max(0, (now - start) / ANIMATION_MS));
        this.values[this.animated] = 1 - (1 - t) * (1 - t); // ease out
        this.request();
        if (t < 1) requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    }

    showMessage(text) {
      this.message.textContent = text;
      this.message.hidden = !text;
    }

    params() {
      const params = { ...this.values };
      if (this.hasCamera) Object.assign(params, this.camera);
      for (const select of this.selects) params[select.name] = select.value;
      if (this.gesture) Object.assign(params, this.gesture);
      return params;
    }

    // Latest wins: while one call runs, newer inputs overwrite the one waiting.
    request() {
      this.wanted = this.params();
      if (this.engine.state !== "ready") this.pending(true); // the numbers shown are not yet this setting's
      // A worker that died mid-session is restarted by the next input; the state waits for it.
      if (this.engine.state === "error" && this.engine.reason === "error-crash") this.engine.start();
      if (!this.busy && this.engine.state === "ready") this.flush();
    }

    async flush() {
      this.busy = true;
      this.root.setAttribute("aria-busy", "true");
      try {
        while (this.wanted) {
          const params = this.wanted;
          this.wanted = null;
          const data = await this.engine.call(this.name, params);
          // A refusal is told in words; a code with no sentence of its own gets the general one.
          if (data.error) this.showMessage(this.msg[`refused-${data.error.code}`] || this.msg["error-refused"]);
          else this.apply(data);
        }
      } catch {
        // The engine failed; its state change has already told the reader.
      } finally {
        this.busy = false;
        if (!this.typing()) this.root.removeAttribute("aria-busy");
        if (this.engine.state === "ready") this.pending(false);
      }
    }

    // A control moved before Python is live: the outputs are dimmed and the widget says they will
    // follow (widgets.css), until the first live state shows this setting or the engine fails.
    pending(on) {
      if (on === this.root.hasAttribute("data-pending")) return;
      this.root.toggleAttribute("data-pending", on);
      const said = this.message.textContent === this.msg["status-pending"];
      if (on && this.message.hidden) this.showMessage(this.msg["status-pending"]);
      else if (!on && said) this.showMessage("");
    }

    apply(data) {
      for (const [key, messageKey] of Object.entries(data.say || {})) {
        const message = this.msg[messageKey];
        // Unchanged words are not rewritten, so that a live region is not announced again.
        for (const el of this.says.get(key) || []) if (el.textContent !== message) el.textContent = message;
        for (const el of this.valuetexts.get(key) || []) el.setAttribute("aria-valuetext", message);
      }
      for (const [name, values] of Object.entries(data.matrices || {})) {
        (this.cells.get(name) || []).forEach((cell, i) => { cell.textContent = values[i]; });
      }
      for (const [key, value] of Object.entries(data.text || {})) {
        for (const el of this.texts.get(key) || []) el.textContent = value;
      }
      // A program comes cut into coloured pieces (widgets/highlight.py), each a span of its class.
      for (const [group, els] of [["code", this.codes], ["snippets", this.snippets]]) {
        for (const [key, byLang] of Object.entries(data.pieces?.[group] || {})) {
          const pieces = byLang[this.lang];
          for (const el of els.get(key) || []) {
            if (el.textContent === pieces.map(([, text]) => text).join("")) continue;
            el.replaceChildren(...pieces.map(([cls, text]) =>
              cls ? Object.assign(document.createElement("span"), {className: cls, textContent: text}) : text));
          }
        }
      }
      for (const [attr, value] of Object.entries(data.root || {})) this.root.setAttribute(attr, value);
      this.fillFields(data.inputs || {});
      for (const [map, source] of [[this.svgs, data.svg], [this.attrs, data.attrs]]) {
        for (const [key, attrs] of Object.entries(source || {})) {
          for (const el of map.get(key) || []) {
            for (const [attr, value] of Object.entries(attrs)) el.setAttribute(attr, value);
          }
        }
      }
      this.root.dataset.state = "ready"; // live once it shows Python's own numbers
    }

    // --- The object turned by hand: a drag on [data-role="arcball"], the arrow keys on it, and
    // [data-turn] buttons. Each sends one gesture (Python's arcball or turn: x0 y0 x1 y1 in the
    // figure's SVG pixels, or tx ty tz) with the parameters held at the press; Python hands the
    // turned quaternion back (`inputs`) and fillFields puts it in the fields.
    bindObject() {
      for (const svg of this.root.querySelectorAll('[data-role="arcball"]')) {
        const size = svg.viewBox.baseVal.width;
        const at = (e) => {
          const box = svg.getBoundingClientRect();
          return { x: ((e.clientX - box.left) * size) / box.width, y: ((e.clientY - box.top) * size) / box.height };
        };
        let press = null;
        svg.addEventListener("pointerdown", (e) => {
          press = { from: at(e), held: { ...this.values }, x: e.clientX, y: e.clientY, type: e.pointerType };
          svg.setPointerCapture(e.pointerId);
        });
        svg.addEventListener("pointermove", (e) => {
          if (!press || !sideways(press, e)) return;
          const to = at(e);
          this.sendGesture({ ...press.held, x0: press.from.x, y0: press.from.y, x1: to.x, y1: to.y });
        });
        const end = () => { press = null; };
        svg.addEventListener("pointerup", end);
        svg.addEventListener("pointercancel", end);
        svg.addEventListener("keydown", (e) => {
          const step = { ArrowLeft: [-ARCBALL_KEY_PX, 0], ArrowRight: [ARCBALL_KEY_PX, 0], ArrowUp: [0, -ARCBALL_KEY_PX], ArrowDown: [0, ARCBALL_KEY_PX] }[e.key];
          if (!step) return;
          e.preventDefault();
          const c = size / 2;
          this.sendGesture({ x0: c, y0: c, x1: c + step[0], y1: c + step[1] });
        });
      }
      for (const button of this.root.querySelectorAll("[data-turn]")) {
        button.addEventListener("click", () => this.sendGesture(JSON.parse(button.dataset.turn)));
      }
    }

    // One request carrying the gesture; later requests carry none.
    sendGesture(gesture) {
      this.gesture = gesture;
      this.request();
      this.gesture = null;
    }

    fillFields(inputs) {
      for (const [name, value] of Object.entries(inputs)) {
        const angle = this.angles.find((a) => (a.range || a.number).name === name);
        angle.number.value = value;
        angle.number.removeAttribute("aria-invalid");
        this.values[name] = Number(value);
        this.invalid.delete(name);
      }
      if (Object.keys(inputs).length && !this.invalid.size && !this.sticky.size) this.showMessage("");
    }
    // --- end of the object turned by hand.

    // The page's status speaks for the engine; the root only carries its state (an engine that
    // waits for the reader, to save data, leaves the prerendered numbers: static).
    engineState(state) {
      if (state === "ready") {
        // The link's state comes first (once), so that the first live numbers are the link's.
        this.busy = true;
        const linked = this.link ? this.link.load() : Promise.resolve();
        linked.catch((error) => {
          // A failed engine has already told the reader; any other failure is said here.
          if (this.engine.state !== "error") this.showMessage(`${this.msg["link-failed"]} (${error.message})`);
        }).finally(() => {
          this.busy = false;
          this.wanted = this.params(); // the reader may have moved a control while Python loaded
          this.flush();
        });
      } else {
        this.root.dataset.state = state === "idle" ? "static" : state;
        if (state === "error") this.pending(false); // the page's status says why; the numbers stay
      }
    }
  }

  const engine = new Engine();
  if (SAVE_DATA) engine.wait();
  else engine.start();
  let attached = false;
  const attachAll = () => {
    if (attached) return;
    attached = true;
    engine.attachStatus(document.querySelector('[data-role="engine"]'));
    for (const root of document.querySelectorAll("[data-widget]")) engine.attach(new View(root, engine));
  };
  // The widgets join once the DOM is parsed and the deferred state.js has run. This async script
  // can run after parsing but before the deferred ones (readyState "interactive" either way):
  // then it waits for DOMContentLoaded, which follows them, or for load if state.js never came.
  if (document.readyState !== "loading" && (window.gimbalState || document.readyState === "complete")) attachAll();
  else {
    document.addEventListener("DOMContentLoaded", attachAll);
    window.addEventListener("load", attachAll);
  }
})();
