// The book's own script, on every page (no library, nothing fetched): scroll boxes that show they
// scroll, numeric table cells that never break, the scorecard's status/evidence filter, and search
// snippets whose TeX reads as text.
"use strict";
(() => {
  const BOXES = ".hoverlib-scroll, div.cell_output .output.text_html, .pst-scrollable-table-container";
  const NUMBER = /^[\s(]*[−\-+~≈<>±]?\s*\d[\d.,]*(\s?(e|E|×10)[−\-+]?\d+)?\s*(%|±\s?[\d.]+(e[−\-+]?\d+)?)?[\s)]*$/;

  function markBoxes() {
    document.querySelectorAll(BOXES).forEach((box) => {
      box.classList.toggle("is-scrollable", box.scrollWidth > box.clientWidth + 1 && !!box.querySelector("table"));
    });
  }

  // every number in a table cell is kept whole: "4.44e-05", "-47.87 ± 365.10j", "0.553 | 0.556"
  // (a range such as "0.1-10" counts as one number)
  const TOKEN = /(?<![\w.])[−\-+]?\d[\d.,]*(?:[eE][−\-+]?\d+)?(?:[−\-–]\d[\d.,]*)?(?:\s?±\s?\d[\d.]*(?:[eE][−\-+]?\d+)?)?j?(?:\s?%)?/g;
  function markNumbers() {
    document.querySelectorAll("article table td, article table th").forEach((cell) => {
      if (!cell.children.length && NUMBER.test(cell.textContent)) { cell.classList.add("num"); return; }
      const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
      const texts = [];
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        if (!n.parentElement.closest(".math, mjx-container, .nowrap, code") && /\d/.test(n.nodeValue)) texts.push(n);
      }
      for (const n of texts) {
        const s = n.nodeValue;
        const parts = [];
        let last = 0;
        for (const m of s.matchAll(TOKEN)) {
          if (m[0].length < 3 || !/[\s±.eE\-−–]/.test(m[0].slice(1))) continue;
          parts.push(document.createTextNode(s.slice(last, m.index)));
          const span = document.createElement("span");
          span.className = "nowrap";
          span.textContent = m[0];
          parts.push(span);
          last = m.index + m[0].length;
        }
        if (!parts.length) continue;
        parts.push(document.createTextNode(s.slice(last)));
        n.replaceWith(...parts);
      }
    });
  }

  // The scorecard: rows carry data-status and data-evidence; ?status=...&evidence=... preselects.
  function scorecardFilter() {
    const form = document.querySelector("form.hoverlib-filter");
    if (!form) return;
    const rows = Array.from(document.querySelectorAll("tr[data-status]"));
    const select = {};
    for (const key of ["status", "evidence"]) {
      select[key] = form.querySelector(`select[name="${key}"]`);
      const values = Array.from(new Set(rows.map((r) => r.dataset[key]))).sort();
      for (const v of values) select[key].add(new Option(v, v));
    }
    const params = new URLSearchParams(window.location.search);
    for (const key of ["status", "evidence"]) {
      if (params.get(key)) select[key].value = params.get(key);
    }
    const count = form.querySelector("output");
    function apply() {
      let n = 0;
      for (const r of rows) {
        const ok = ["status", "evidence"].every((k) => !select[k].value || r.dataset[k] === select[k].value);
        r.classList.toggle("hoverlib-hidden", !ok);
        n += ok;
      }
      document.querySelectorAll("[data-group]").forEach((g) => {
        g.classList.toggle("hoverlib-hidden", !g.querySelector("tr[data-status]:not(.hoverlib-hidden)"));
      });
      count.textContent = `${n} of ${rows.length} rows shown`;
      const q = new URLSearchParams();
      for (const k of ["status", "evidence"]) if (select[k].value) q.set(k, select[k].value);
      const search = q.toString() ? `?${q}` : "";
      if (search !== window.location.search) history.replaceState(null, "", `${window.location.pathname}${search}${window.location.hash}`);
      markBoxes();
    }
    form.addEventListener("change", apply);
    form.addEventListener("submit", (e) => e.preventDefault());
    form.querySelector('button[type="reset"]').addEventListener("click", () => setTimeout(apply, 0));
    form.hidden = false;
    apply();
    if (window.location.hash) {
      const target = document.getElementById(decodeURIComponent(window.location.hash.slice(1)));
      if (target) target.scrollIntoView();
    }
  }

  // Search snippets are cut from the pages' HTML, where mathematics is still TeX: show it as text.
  const GREEK = "alpha α beta β gamma γ delta δ epsilon ε varepsilon ε zeta ζ eta η theta θ kappa κ lambda λ mu μ nu ν xi ξ pi π rho ρ sigma σ tau τ phi φ varphi φ chi χ psi ψ omega ω Gamma Γ Delta Δ Theta Θ Lambda Λ Pi Π Sigma Σ Phi Φ Psi Ψ Omega Ω times × cdot · le ≤ leq ≤ ge ≥ geq ≥ approx ≈ pm ± infty ∞ to → dots … ldots … partial ∂";
  const SYMBOL = Object.fromEntries(GREEK.split(" ").reduce((acc, w, i, a) => (i % 2 ? acc : acc.concat([[w, a[i + 1]]])), []));
  function texToText(tex) {
    return tex
      .replace(/\\[dt]?frac\{([^{}]*)\}\{([^{}]*)\}/g, "($1)/($2)")
      .replace(/\\([A-Za-z]+)/g, (m, name) => (name in SYMBOL ? SYMBOL[name] : /^(mathrm|text|mathit|mathbf|left|right|big|Big|dot|bar|hat|tilde|underline|overline)$/.test(name) ? "" : name))
      .replace(/\\[,;:! ]/g, " ")
      .replace(/[{}]/g, "")
      .replace(/[_^]/g, "");
  }
  function plainMath(text) {
    return text.replace(/\\\((.+?)\\\)/gs, (m, t) => texToText(t)).replace(/\\\[(.+?)\\\]/gs, (m, t) => texToText(t));
  }
  function patchSearch() {
    // searchtools.js declares `const Search` (a global binding, not a window property)
    if (typeof Search === "undefined" || typeof Search.htmlToText !== "function" || Search.hoverlibPlain) return;
    const htmlToText = Search.htmlToText;
    Search.htmlToText = (html, anchor) => plainMath(htmlToText(html, anchor));
    Search.hoverlibPlain = true;
  }

  // A display equation wider than its box: set a little smaller (down to MIN_MATH of its size) so that
  // it fits with its tag; what still does not fit (a phone) scrolls from its left edge, with a shadow.
  const MIN_MATH = 0.72;
  function fitEquations() {
    document.querySelectorAll("div.math").forEach((box) => {
      const mc = box.querySelector('mjx-container[display="true"]');
      if (!mc) return;
      if (mc.dataset.hoverlibSize === undefined) mc.dataset.hoverlibSize = mc.style.fontSize || "100%";
      mc.style.fontSize = mc.dataset.hoverlibSize;
      const ratio = box.clientWidth / box.scrollWidth;
      if (ratio < 1) mc.style.fontSize = `${parseFloat(mc.dataset.hoverlibSize) * Math.max(ratio * 0.99, MIN_MATH)}%`;
      box.classList.toggle("math-scrolls", box.scrollWidth > box.clientWidth + 1);
    });
  }

  function ready() {
    patchSearch();
    markNumbers();
    markBoxes();
    scorecardFilter();
    // MathJax loads deferred: once the page has loaded, wait for its typesetting, then fit the equations
    const afterMath = () => {
      const mj = window.MathJax;
      if (mj && mj.startup && mj.startup.promise) mj.startup.promise.then(() => { fitEquations(); markBoxes(); });
    };
    if (document.readyState === "complete") afterMath();
    else window.addEventListener("load", afterMath);
    window.addEventListener("resize", () => { fitEquations(); markBoxes(); });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", ready);
  else ready();
})();
