/* skewwind: render TeX with the vendored KaTeX, offline.
 *
 * Shared by the mdBook derivation book (loaded through book.toml
 * `additional-js`) and by rustdoc (loaded by docs/katex-header.html).
 * Needs katex.min.js and contrib/auto-render.min.js loaded before it.
 *
 * What it renders, in this order:
 *   1. fenced code blocks with the language `math` (```math ... ```),
 *      as display maths; their text is taken verbatim, so nothing in them
 *      needs escaping (the recommended form for display maths in rustdoc);
 *   2. inline code directly wrapped in dollars, $`...`$, as inline maths;
 *   3. everything else through KaTeX auto-render with the delimiters
 *      $$...$$ and \[...\] (display), \(...\) and $...$ (inline).
 * Text inside <pre>, <code>, <script>, ... and inside any element with the
 * class "nomath" is left alone (the book's preprocessor wraps literal
 * dollars in <span class="nomath">).
 *
 * Errors never throw: a formula KaTeX cannot parse is shown in red with
 * class "katex-error", which scripts/check_book.py's DOM check rejects.
 */
(function () {
  "use strict";

  var DELIMITERS = [
    { left: "$$", right: "$$", display: true },
    { left: "\\[", right: "\\]", display: true },
    { left: "\\(", right: "\\)", display: false },
    { left: "$", right: "$", display: false }
  ];

  function options(display) {
    return { displayMode: display, throwOnError: false, output: "htmlAndMathml" };
  }

  function renderFences(root) {
    // mdBook: <pre><code class="language-math">; rustdoc: <pre class="language-math"><code>.
    var blocks = root.querySelectorAll("pre > code.language-math, pre.language-math");
    for (var i = 0; i < blocks.length; i++) {
      var el = blocks[i];
      var pre = el.tagName === "PRE" ? el : el.parentNode;
      if (!pre.parentNode) continue; // already replaced
      var code = el.tagName === "PRE" ? (el.querySelector("code") || el) : el;
      var div = document.createElement("div");
      div.className = "math-display";
      window.katex.render(code.textContent, div, options(true));
      // rustdoc wraps blocks in a flex <div class="example-wrap">: replace it too.
      var wrap = pre.parentNode;
      var target = wrap.classList && wrap.classList.contains("example-wrap") &&
        wrap.children.length === 1 ? wrap : pre;
      target.parentNode.replaceChild(div, target);
    }
  }

  function renderBacktickInline(root) {
    var codes = root.querySelectorAll("code");
    for (var i = 0; i < codes.length; i++) {
      var code = codes[i];
      if (code.closest("pre")) continue;
      var prev = code.previousSibling, next = code.nextSibling;
      if (!prev || !next || prev.nodeType !== 3 || next.nodeType !== 3) continue;
      if (prev.data.slice(-1) !== "$" || next.data.charAt(0) !== "$") continue;
      prev.data = prev.data.slice(0, -1);
      next.data = next.data.slice(1);
      var span = document.createElement("span");
      span.className = "math-inline";
      window.katex.render(code.textContent, span, options(false));
      code.parentNode.replaceChild(span, code);
    }
  }

  function run() {
    if (!window.katex || !window.renderMathInElement) {
      if (window.console) console.error("skewwind-math: KaTeX was not loaded");
      return;
    }
    var root = document.body;
    renderFences(root);
    renderBacktickInline(root);
    window.renderMathInElement(root, {
      delimiters: DELIMITERS,
      ignoredClasses: ["nomath"],
      throwOnError: false,
      output: "htmlAndMathml"
    });
    document.documentElement.setAttribute("data-skewwind-math", "rendered");
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", run);
  } else {
    run();
  }
})();
