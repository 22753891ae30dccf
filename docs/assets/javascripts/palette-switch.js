// While the reader switches between light and dark, nothing animates the change of colours: the
// body carries gl-palette-switching until two frames later (rendering.css). This listens in the
// capture phase, so the class is on before Material's palette restyles the page. (Material's own
// rule for this was keyed on an attribute it also sets as the page loads: hooks/palette_switch.py.)
document.addEventListener("change", (event) => {
  if (!(event.target instanceof Element) || !event.target.matches("[data-md-color-media]")) return;
  document.body.classList.add("gl-palette-switching");
  requestAnimationFrame(() => requestAnimationFrame(() => document.body.classList.remove("gl-palette-switching")));
}, true);
