// A display formula is a tab stop only while it is wider than its column, that is while it
// scrolls sideways: the keyboard can then scroll it, and one that fits is no empty stop. The
// build gives each one tabindex="0" (hooks/math_prerender.py), which stays without script. A
// ResizeObserver reports each formula once it is laid out (a block that content-visibility
// skips, later) and again whenever the column's width changes.
(() => {
  const observer = new ResizeObserver((entries) => {
    for (const { target } of entries) {
      if (target.scrollWidth > target.clientWidth + 1) target.setAttribute("tabindex", "0");
      else if (document.activeElement !== target) target.removeAttribute("tabindex");
    }
  });
  for (const formula of document.querySelectorAll(".md-content div.arithmatex")) observer.observe(formula);
})();
