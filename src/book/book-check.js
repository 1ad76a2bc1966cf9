/* book-check.js -- the self-check of one page of the woven book.
 * Loaded by every page (src/book/page.html); on the load event it writes its
 * findings, one per line, into <pre id="book-check" hidden>, which
 * check-book.sh reads from the DOM that headless Chromium dumps:
 *   count KIND N [EXPECTED]   how many things of a kind were checked
 *   fail KIND DETAIL          a failure (missing image, dangling anchor,
 *                             a display wider than the page, ...)
 *   link HREF                 a relative link to another file, checked by
 *                             check-book.sh against the files and their DOMs
 *   external HREF             a link off the site (counted, not followed)
 * Support code for the woven book: explains no physics. */
(function () {
  'use strict';
  function run() {
    var out = [];
    function fail(kind, detail) { out.push('fail ' + kind + ' ' + String(detail).replace(/\s+/g, ' ')); }
    var i;

    // images: each <img> must have loaded and have a width
    var imgs = document.images;
    for (i = 0; i < imgs.length; i++) {
      if (!imgs[i].complete || imgs[i].naturalWidth === 0) fail('image', imgs[i].getAttribute('src'));
    }
    out.push('count images ' + imgs.length);

    // links: same-page anchors here, other files by check-book.sh
    var links = document.querySelectorAll('a[href]'), anchors = 0;
    for (i = 0; i < links.length; i++) {
      var href = links[i].getAttribute('href');
      if (/^[a-z][a-z0-9+.\-]*:/i.test(href)) { out.push('external ' + href); continue; }
      if (href.charAt(0) === '#') {
        anchors++;
        if (href.length < 2 || !document.getElementById(decodeURIComponent(href.slice(1)))) fail('anchor', href);
      } else {
        out.push('link ' + href);
      }
    }
    out.push('count anchors ' + anchors);
    out.push('count links ' + links.length);

    // resources: an offline book loads nothing from the network
    var res = document.querySelectorAll('img[src], script[src], link[href], iframe[src], source[src], video[src], audio[src]');
    for (i = 0; i < res.length; i++) {
      var u = res[i].getAttribute('src') || res[i].getAttribute('href');
      if (/^[a-z][a-z0-9+.\-]*:/i.test(u) && !/^data:/i.test(u)) fail('resource', u);
    }
    // book.css sets --book-css on :root: it loaded and applies
    if (getComputedStyle(document.documentElement).getPropertyValue('--book-css').trim() !== '1') fail('resource', 'book.css did not load');
    out.push('count resources ' + res.length);

    // chunk references: resolved, and pointing at a chunk of that name
    var refs = document.querySelectorAll('.chunk-ref');
    for (i = 0; i < refs.length; i++) {
      var r = refs[i], name = r.getAttribute('data-chunk-name');
      if (r.classList.contains('chunk-unresolved')) { fail('chunkref', 'unresolved <<' + name + '>>'); continue; }
      var h = r.getAttribute('href') || '#';
      if (h.charAt(0) !== '#') continue; // a chunk of another part of the chapter: a link, checked as one
      var t = document.getElementById(h.slice(1));
      if (!t || !t.classList.contains('chunk')) fail('chunkref', '<<' + name + '>> points to no chunk');
      else if (t.getAttribute('data-chunk-name') !== name) fail('chunkref', '<<' + name + '>> points to chunk ' + t.getAttribute('data-chunk-name'));
    }
    var chunks = document.querySelectorAll('.chunk');
    var meta = function (n) { var m = document.querySelector('meta[name="' + n + '"]'); return m ? m.getAttribute('content') : ''; };
    out.push('count chunkrefs ' + refs.length + ' ' + meta('book-chunk-refs'));
    out.push('count chunks ' + chunks.length + ' ' + meta('book-chunks'));

    // math: every $...$ of the source is a laid-out MathML element
    var maths = document.getElementsByTagName('math');
    for (i = 0; i < maths.length; i++) {
      var m = maths[i];
      if (typeof MathMLElement === 'undefined' || !(m instanceof MathMLElement)) fail('math', 'not MathML: ' + m.textContent);
      else if (m.getBoundingClientRect().width <= 0) fail('math', 'not laid out: ' + m.textContent);
    }
    var spans = document.querySelectorAll('span.math');
    for (i = 0; i < spans.length; i++) {
      if (!spans[i].getElementsByTagName('math').length) fail('math', 'not converted: ' + spans[i].textContent);
    }
    var walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, null), node;
    while ((node = walker.nextNode())) {
      if (node.nodeValue.indexOf('$') < 0) continue;
      var p = node.parentNode, skip = false;
      for (; p && p !== document.body; p = p.parentNode) {
        if (/^(PRE|CODE|SCRIPT|STYLE|MATH)$/i.test(p.nodeName) || p.id === 'book-check') { skip = true; break; }
      }
      if (!skip) fail('math', 'stray $ in text: ' + node.nodeValue.slice(0, 80));
    }
    // raw TeX: a control word (\frac, \tilde) left in the prose
    walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, null);
    while ((node = walker.nextNode())) {
      var tex = /\\[A-Za-z]{2,}/.exec(node.nodeValue);
      if (!tex) continue;
      var q = node.parentNode, inside = false;
      for (; q && q !== document.body; q = q.parentNode) {
        if (/^(PRE|CODE|SCRIPT|STYLE|MATH)$/i.test(q.nodeName) || q.id === 'book-check') { inside = true; break; }
      }
      if (!inside) fail('math', 'raw TeX ' + tex[0] + ' in text: ' + node.nodeValue.slice(0, 80));
    }
    // accents: a combining character as an accent is set beside its base,
    // not over it (page.sh rewrites them into spacing forms)
    var accents = document.querySelectorAll('mo[accent="true"], mover > mo, munder > mo');
    for (i = 0; i < accents.length; i++) {
      if (/^[\u0300-\u036f\u20d0-\u20ff]$/.test(accents[i].textContent)) {
        fail('math', 'combining accent U+' + accents[i].textContent.charCodeAt(0).toString(16) + ' in ' + accents[i].parentNode.textContent);
      }
    }
    // the math font (book.css): an OpenType MATH font, loaded from the book
    if (maths.length > 0) {
      var mathFont = null;
      document.fonts.forEach(function (f) { if (f.family.replace(/["']/g, '') === 'Book Math') mathFont = f; });
      if (!mathFont) fail('math', 'book.css declares no "Book Math" font');
      else if (mathFont.status !== 'loaded') fail('math', 'the math font (fonts/book-math.otf) is ' + mathFont.status);
      else if (getComputedStyle(maths[0]).fontFamily.replace(/["']/g, '').indexOf('Book Math') !== 0) fail('math', 'math is not set in Book Math');
    }
    out.push('count math ' + maths.length + ' ' + meta('book-math'));

    // a page longer than the window opens with a table of contents that
    // links every section (h2 with an id) of the page
    var tall = document.documentElement.scrollHeight > window.innerHeight;
    var toc = document.getElementById('TOC');
    var secs = document.querySelectorAll('main h2[id]'), listed = 0;
    if (tall && !toc) fail('toc', 'a page of ' + document.documentElement.scrollHeight + ' px has no table of contents');
    if (toc) {
      for (i = 0; i < secs.length; i++) {
        if (toc.contains(secs[i])) continue;
        if (toc.querySelector('a[href="#' + CSS.escape(secs[i].id) + '"]')) listed++;
        else fail('toc', 'section ' + secs[i].id + ' (' + secs[i].textContent.slice(0, 60) + ') is not in the table of contents');
      }
    }
    out.push('count toc ' + listed + ' ' + secs.length + ' ' + (tall ? 'tall' : 'short') + ' ' + (toc ? 'toc' : 'none'));

    // overflow: no display equation, table or code block wider than its box
    // (hidden behind a scroll bar) or running off the page, at the window
    // width check-book.sh opens the page with
    var W = document.documentElement.clientWidth;
    var wide = document.querySelectorAll('math[display="block"], pre, table');
    for (i = 0; i < wide.length; i++) {
      var w = wide[i], rect = w.getBoundingClientRect();
      if (w.id === 'book-check' || rect.width === 0) continue;
      if (w.scrollWidth > w.clientWidth + 1 || rect.right > W + 1 || rect.left < -1) {
        fail('overflow', w.tagName.toLowerCase() + ' ' + w.scrollWidth + 'px in ' + w.clientWidth + 'px: '
             + (w.textContent || '').replace(/\s+/g, ' ').slice(0, 60));
      }
    }
    out.push('count wide ' + wide.length);

    var box = document.getElementById('book-check');
    box.textContent = out.join('\n') + '\ndone\n';
  }
  window.addEventListener('load', run);
}());
