// What tools/print_pdf.py checks and adds before Chromium prints the single-page build:
// (pages) => {problems, titles, images, equations}
(pages) => {
  const problems = [];
  const main = document.querySelector('article.bd-article') || document.querySelector('main');
  // each page of the book starts on a new sheet; note which are present
  const titles = [];
  for (const page of pages) {
    const marker = document.getElementById('document-' + page);
    const section = page === pages[0] ? main.querySelector('section') : marker && marker.nextElementSibling;
    const h1 = section && section.querySelector(':scope > h1, :scope > h2');
    if (!h1) { problems.push(`page ${page}: not in the single-page build (no heading)`); continue; }
    if (page !== pages[0]) section.style.breakBefore = 'page';
    titles.push([page, h1.id || section.id, h1.innerText.replace(/#$/, '').trim()]);
  }
  document.querySelectorAll('mjx-merror').forEach((e) => problems.push('MathJax error: ' + (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 80)));
  const c = main.cloneNode(true);
  c.querySelectorAll('pre, code, .highlight, mjx-container, script, style').forEach((e) => e.remove());
  const raw = (c.innerText.match(/\$\$|\\begin\{|\\\[/g) || []).length;
  if (raw) problems.push(`${raw} display equation(s) left as raw TeX`);
  const broken = Array.from(document.images).filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.getAttribute('src'));
  broken.forEach((s) => problems.push('image did not load: ' + s));
  // the title page: the theme's print-only title and contents (#jb-print-docs-body), then the provenance
  const front = document.getElementById('jb-print-docs-body');
  const prov = document.querySelector('.hoverlib-provenance');
  if (!front) problems.push('no print title page (#jb-print-docs-body) in the single-page build');
  if (!prov) problems.push('no provenance line in the single-page build');
  if (front && prov) {
    const p = document.createElement('p');
    p.className = 'hoverlib-book-prov';
    p.textContent = 'The heave-control replication team. ' + prov.innerText;
    front.querySelector('h1').after(p);
    front.style.breakAfter = 'page';
  }
  return {problems, titles, images: document.images.length, equations: document.querySelectorAll('mjx-container[display="true"]').length};
}
