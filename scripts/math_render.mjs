// Typeset a JSON list of {tex, display} read from stdin as MathML (Temml); print the list of
// MathML strings. Any error in the TeX fails loudly, naming the formula.
import temml from "temml";

const SCRIPTED = new Set(["msub", "msup", "msubsup", "munder", "mover", "munderover"]);

// TeX sets no space around operators in a subscript or superscript (k+1 in M_{k+1}); Chromium
// spaces them as on the baseline, so each operator there gets zero spacing of its own.
function tightScripts(node, inScript = false) {
  if (!node || !Array.isArray(node.children)) return;
  if (inScript && node.type === "mo" && !("lspace" in node.attributes)) {
    node.setAttribute("lspace", "0em");
    node.setAttribute("rspace", "0em");
  }
  const scripted = SCRIPTED.has(node.type);
  node.children.forEach((child, i) => tightScripts(child, inScript || (scripted && i > 0)));
}

let input = "";
process.stdin.setEncoding("utf8");
for await (const chunk of process.stdin) input += chunk;
const out = JSON.parse(input).map(({ tex, display }) => {
  try {
    // No TeX annotation: the page's text is the MathML, read by screen readers and find-in-page.
    // The tree (Temml's exported __renderToMathMLTree, what renderToString writes out) is
    // adjusted before it is written.
    // An inline formula may break after a top-level relation or operator, as TeX's do (wrap: "tex",
    // with temml.css's flex-wrap): a long one would otherwise widen a phone's page.
    const tree = temml.__renderToMathMLTree(tex, { displayMode: display, throwOnError: true, annotate: false, wrap: "tex" });
    tightScripts(tree);
    return tree.toMarkup();
  } catch (err) {
    console.error(`temml: ${err.message}\n  in: ${tex}`);
    process.exit(1);
  }
});
process.stdout.write(JSON.stringify(out));
