// What a reader sees on one page, as lists of defects by kind (tests_browser/test_site.py runs it).
// Called as (width) => {kind: [message, ...]}; the column is the article's content box.
(width) => {
  const D = {};
  const add = (k, m) => { (D[k] = D[k] || []).push(m); };
  const short = (s) => (s || "").replace(/\s+/g, " ").trim().slice(0, 90);
  const article = document.querySelector("article.bd-article") || document.querySelector("main") || document.body;
  const acs = getComputedStyle(article);
  const ar = article.getBoundingClientRect();
  const colLeft = ar.left + parseFloat(acs.paddingLeft);
  const colRight = ar.right - parseFloat(acs.paddingRight);
  const overflowX = (e) => getComputedStyle(e).overflowX;
  const scrolls = (e) => ["auto", "scroll"].includes(overflowX(e));
  const scrollBox = (el) => {
    for (let e = el.parentElement; e && e !== article && e !== document.body; e = e.parentElement) {
      if (scrolls(e)) return e;
    }
    return null;
  };
  const shown = (e) => !!(e.offsetParent || e.getClientRects().length) && getComputedStyle(e).visibility !== "hidden";
  const TEX = /\\[A-Za-z]{2,}|\\[(){}\[\]]|\$[^\s$][^$]{0,80}\$|\$\$|\^\{|_\{/;
  const ASCII_MATH = /(^|[\s(=,])([A-Za-z]{1,6}_[A-Za-z0-9]{1,4}|[A-Za-z)|]\^-?\d)(?=$|[\s),=:;+\-/])/;

  // 1. display equations: every glyph reachable (nothing left of a scroll origin, nothing clipped)
  document.querySelectorAll('mjx-container[display="true"]').forEach((mc, i) => {
    if (!shown(mc)) return;
    const glyphs = mc.querySelectorAll("mjx-c, mjx-line, mjx-mtext");
    if (!glyphs.length) return;
    let l = Infinity, r = -Infinity;
    glyphs.forEach((g) => { const b = g.getBoundingClientRect(); if (b.width) { l = Math.min(l, b.left); r = Math.max(r, b.right); } });
    const label = short(((mc.closest("[id]") || {}).id || "") + " " + (mc.querySelector("mjx-labels") || mc).textContent).slice(0, 60);
    // walk out through every box that clips: what lies left of a box's edge can never be scrolled to,
    // what lies right of it is cut unless the box scrolls; a scroll box shows its own extent to the next
    for (let e = mc; e && e !== document.body; e = e.parentElement) {
      if (overflowX(e) === "visible") continue;
      const b = e.getBoundingClientRect();
      const left = b.left + e.clientLeft, right = left + e.clientWidth;
      if (l < left - 1) { add("equation-cut", `equation ${i + 1} (${label}): ${Math.round(left - l)} px cut at the left`); return; }
      if (r > right + 1 && !scrolls(e)) { add("equation-cut", `equation ${i + 1} (${label}): ${Math.round(r - right)} px cut at the right`); return; }
      if (scrolls(e)) { l = Math.max(l, left); r = Math.min(r, right); }
    }
    if (r > colRight + 1 || l < colLeft - 1) add("equation-cut", `equation ${i + 1} (${label}): runs past the column`);
  });

  // 2. MathJax errors, raw TeX in text, titles and link texts
  document.querySelectorAll("mjx-merror").forEach((e) => add("mathjax-error", short(e.getAttribute("data-mjx-error") || e.textContent)));
  if (TEX.test(document.title)) add("raw-tex", `page title: ${short(document.title)}`);
  const strip = (el) => { const c = el.cloneNode(true); c.querySelectorAll("pre, code, .highlight, mjx-container, script, style, .MathJax_Preview").forEach((x) => x.remove()); return c; };
  const body = strip(document.querySelector("main") || document.body);
  const text = body.innerText || body.textContent;
  let m, seen = 0; const re = new RegExp(TEX.source, "g");
  while ((m = re.exec(text)) && seen < 20) { seen++; add("raw-tex", `text: ...${short(text.slice(Math.max(0, m.index - 40), m.index + 40))}...`); re.lastIndex = m.index + 40; }
  document.querySelectorAll("a").forEach((a) => {
    if (a.closest("pre, .highlight")) return;
    const t = strip(a).textContent;
    if (TEX.test(t)) add("raw-tex", `link text: ${short(t)}`);
  });

  // 3. tables: fit the column at desktop width; scroll in a box with the first column in view on a phone
  const tables = Array.from(article.querySelectorAll("table")).filter((t) => shown(t) && !t.closest(".highlight"));
  tables.forEach((t, i) => {
    const b = t.getBoundingClientRect();
    const box = scrollBox(t);
    const name = `table ${i + 1} (${short((t.querySelector("caption, th") || t).textContent).slice(0, 40)})`;
    const inBox = box && box.getBoundingClientRect().right <= colRight + 1;
    const wider = t.scrollWidth > (inBox ? box.clientWidth : colRight - b.left) + 1 || (!inBox && b.right > colRight + 1);
    if (!wider) return;
    if (width >= 1000) add("table-wide", `${name} is ${Math.round(b.width)} px in a ${Math.round(inBox ? box.clientWidth : colRight - colLeft)} px column`);
    else if (!inBox) add("table-no-scroll-box", `${name} runs ${Math.round(b.right - colRight)} px past the column without a scroll box`);
    else {
      const first = t.querySelector("tbody tr > :first-child");
      if (first && getComputedStyle(first).position !== "sticky") add("table-first-column", `${name} scrolls without its first column kept in view`);
    }
  });
  // numbers and words broken across lines, ellipsed and ASCII-maths labels (table cells)
  const lines = (node, start, end) => {
    const rg = document.createRange(); rg.setStart(node, start); rg.setEnd(node, end);
    return new Set(Array.from(rg.getClientRects()).filter((q) => q.width > 0).map((q) => Math.round(q.top))).size;
  };
  tables.forEach((t) => {
    t.querySelectorAll("td, th").forEach((cell) => {
      const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
      for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        if (n.parentElement.closest("mjx-container, pre")) continue;
        const s = n.nodeValue;
        if (n.parentElement.closest("code")) {
          // an API member's name in the reference's tables: whole, never broken inside a word
          if (!n.parentElement.closest("table.autosummary td:first-child")) continue;
          for (const mm of s.matchAll(/[A-Za-z0-9]{3,}/g)) {
            if (lines(n, mm.index, mm.index + mm[0].length) > 1) add("word-broken", `"${mm[0]}" in "${short(cell.textContent).slice(0, 50)}"`);
          }
          continue;
        }
        for (const mm of s.matchAll(/(?<![\w.\-−])[−\-+]?\d[\d.,]*\d(?:[eE][+\-]?\d+)?(?:\s?±\s?\d[\d.]*(?:[eE][+\-]?\d+)?)?/g)) {
          if (mm[0].length > 2 && lines(n, mm.index, mm.index + mm[0].length) > 1) add("number-broken", `"${mm[0]}" in "${short(cell.textContent).slice(0, 50)}"`);
        }
        for (const mm of s.matchAll(/[A-Za-z]{3,}/g)) {
          if (lines(n, mm.index, mm.index + mm[0].length) > 1) add("word-broken", `"${mm[0]}" in "${short(cell.textContent).slice(0, 50)}"`);
        }
      }
      const ct = strip(cell).textContent.trim();
      if (/(…|\.\.\.)$/.test(ct) || (getComputedStyle(cell).textOverflow === "ellipsis" && cell.scrollWidth > cell.clientWidth)) add("label-ellipsed", short(ct).slice(-60));
      if (ASCII_MATH.test(ct) && !cell.querySelector("code")) add(t.classList.contains("hoverlib-card") ? "ascii-math" : "ascii-math-other", short(ct).slice(0, 70));
    });
  });

  // 4. figures: at least 3/4 of the declared width at desktop width, text >= 9 pt as shown, a link to full size
  article.querySelectorAll("img").forEach((img) => {
    if (!shown(img) || !img.naturalWidth) return;
    const src = (img.getAttribute("src") || "").split("/").pop();
    // the drawn width the HTML declares: its width attribute, or the width docutils writes as inline style
    const declared = parseFloat(img.getAttribute("width")) || parseFloat(img.style.width) || img.naturalWidth;
    const w = img.getBoundingClientRect().width;
    const a = img.closest("a[href]");
    if (!a || !a.getAttribute("href").endsWith(src)) add("figure-no-link", `${src.slice(0, 16)} is not linked to its full-size file`);
    if (width < 1000) return;
    if (w < 0.75 * declared - 0.5) add("figure-small", `${src.slice(0, 16)} shown ${Math.round(w)} px of its ${Math.round(declared)} px`);
    const fig = img.closest("figure");
    const cls = fig ? Array.from(fig.classList).find((c) => c.startsWith("fontpt-")) : null;
    if (cls) {
      const pt = parseFloat(cls.slice(7).replace("-", ".")) * w / declared;
      if (pt < 8.95) add("figure-text-small", `${src.slice(0, 16)}: smallest text ${pt.toFixed(1)} pt as shown`);
    }
  });

  // 5. page level: nothing makes the page scroll sideways
  const over = document.documentElement.scrollWidth - window.innerWidth;
  if (over > 1) add("page-sideways", `the page is ${over} px wider than the window`);

  // reported, not failed (the pages' code cells are being reworked): code cut at the right, bare dict outputs
  document.querySelectorAll(".cell_input pre").forEach((p) => {
    if (shown(p) && p.scrollWidth > p.clientWidth + 1) {
      const cut = p.textContent.split("\n").filter((ln) => ln.length * (p.scrollWidth / Math.max(...p.textContent.split("\n").map((x) => x.length), 1)) > p.clientWidth).length;
      add("code-cut", `${cut} line(s) cut at the right: ${short(p.textContent).slice(0, 50)}`);
    }
  });
  document.querySelectorAll(".cell_output .output.text_plain pre, .cell_output pre").forEach((p) => {
    const t = p.textContent.trim();
    if (shown(p) && /^\{[\s\S]*\}$/.test(t)) add("bare-output", short(t).slice(0, 60));
  });
  return D;
}
