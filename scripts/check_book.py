#!/usr/bin/env python3
"""Checks on the built derivation book and rustdoc (Python 3 stdlib only).

  check_book.py html BOOK_DIR SRC_DIR
      Static checks of `mdbook build` output:
      * pages: every .md under SRC_DIR (except SUMMARY.md) became a page, so
        no page is left out of SUMMARY.md;
      * links: every relative href/src of the book's pages (api/ excluded)
        points at an existing file, and #fragments at an existing id;
      * maths survived Markdown: every formula found in the source by the
        preprocessor (scripts/mdbook_tex.py) appears verbatim in the page's
        text, delimiters included, e.g. `\\(x_1\\)` must not have become
        `(x_1)`, nor `$a_i b_j$` `$a<em>i b</em>j$`;
      * and, independently of the source, no HTML tag (<em>, <strong>, <a>,
        <br>, ...) sits between two math delimiters in the page.

  check_book.py rustdoc-lint PATH...
      Lints maths in the doc comments (/// and //!) of the .rs files under
      PATH: rustdoc has no TeX preprocessor, so a $...$ or $$...$$ formula
      containing a backslash before punctuation, '*', '_' after a
      non-alphanumeric, '[', '<' or an entity would be mangled by Markdown;
      such formulas must use $`...`$ (inline) or a ```math block (display),
      which skewwind-math.js renders verbatim.

  check_book.py dom DUMP.html [--min N] [--label NAME] [--overflow]
      Checks a DOM dumped by `chromium --dump-dom` after KaTeX ran: at least
      N (default 1) elements with class "katex", no "katex-error", and no
      math delimiter ($, \\(, \\[) left over in the visible text outside
      code, pre and class="nomath". With --overflow, also no display formula
      marked data-overflow="CONTENT>BOX" by screenshot-book.sh's probe (wider
      than its box: it runs off the page), and the probe must have run.

Exit status 0 when clean, 1 with one line per problem on stderr otherwise.
"""

import html
import os
import re
import sys
from html.parser import HTMLParser

sys.dont_write_bytecode = True  # no __pycache__ in the work tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdbook_tex  # noqa: E402

VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta",
        "param", "source", "track", "wbr"}
SKIP_TAGS = {"script", "style", "noscript", "pre", "code", "textarea", "template", "head", "title"}


class TextCollector(HTMLParser):
    """Collects text, skipping SKIP_TAGS subtrees and elements with a class in
    skip_classes. Optionally restricted to the inside of <main>."""

    def __init__(self, skip_classes=(), only_main=False):
        super().__init__(convert_charrefs=True)
        self.skip_classes = set(skip_classes)
        self.only_main = only_main
        self.depth = 0
        self.skip_at = None     # depth at which the skipped subtree started
        self.main_at = None
        self.in_main = not only_main
        self.parts = []
        self.classes = {}        # class token -> count
        self.ids = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for tok in (a.get("class") or "").split():
            self.classes[tok] = self.classes.get(tok, 0) + 1
        if a.get("id"):
            self.ids.add(a["id"])
        if tag in VOID:
            return
        self.depth += 1
        if self.only_main and tag == "main" and self.main_at is None:
            self.main_at, self.in_main = self.depth, True
        if self.skip_at is None:
            cls = set((a.get("class") or "").split())
            if tag in SKIP_TAGS or cls & self.skip_classes:
                self.skip_at = self.depth

    def handle_startendtag(self, tag, attrs):
        a = dict(attrs)
        for tok in (a.get("class") or "").split():
            self.classes[tok] = self.classes.get(tok, 0) + 1

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if self.skip_at is not None and self.depth == self.skip_at:
            self.skip_at = None
        if self.main_at is not None and self.depth == self.main_at:
            self.in_main, self.main_at = False, -1
        self.depth -= 1

    def handle_data(self, data):
        if self.in_main and self.skip_at is None:
            self.parts.append(data)

    def text(self):
        return "".join(self.parts)


def norm(s):
    return re.sub(r"\s+", " ", s).strip()


def squash(s):
    """Whitespace-free form, for comparing TeX source with page text."""
    return re.sub(r"\s+", "", s)


def page_for(md_rel):
    """mdBook output page of a source file (README.md becomes index.html)."""
    d, f = os.path.split(md_rel)
    if f == "README.md":
        f = "index.md"
    return os.path.join(d, f[:-3] + ".html")


# ------------------------------------------------------------------ html

ATTR_RE = re.compile(r"""\s(?:href|src)\s*=\s*("[^"]*"|'[^']*')""", re.IGNORECASE)
ID_RE = re.compile(r"""\s(?:id|name)\s*=\s*("[^"]*"|'[^']*')""", re.IGNORECASE)
SCHEME_RE = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")
MAIN_RE = re.compile(r"<main\b[^>]*>(.*?)</main>", re.DOTALL | re.IGNORECASE)
STRIP_RE = re.compile(r"<(pre|code|script|style)\b.*?</\1>", re.DOTALL | re.IGNORECASE)
NOMATH_RE = re.compile(r'<span class="nomath">\$</span>')
MATH_REGION_RES = [
    re.compile(r"\$\$((?:\\.|[^$\\]|\$(?!\$))*?)\$\$", re.DOTALL),
    re.compile(r"\\\[(.*?)\\\]", re.DOTALL),
    re.compile(r"\\\((.*?)\\\)", re.DOTALL),
    re.compile(r"\$((?:\\.|[^$\\])+?)\$", re.DOTALL),
]

_ids_cache = {}


def ids_of(path):
    if path not in _ids_cache:
        with open(path, encoding="utf-8", errors="replace") as f:
            _ids_cache[path] = {html.unescape(m.group(1)[1:-1]) for m in ID_RE.finditer(f.read())}
    return _ids_cache[path]


def check_links(book, page, raw, problems):
    here = os.path.dirname(os.path.join(book, page))
    for m in ATTR_RE.finditer(raw):
        url = html.unescape(m.group(1)[1:-1]).strip()
        if not url or SCHEME_RE.match(url) or url.startswith("//"):
            continue  # external or data:/mailto:/javascript:
        path, _, frag = url.partition("#")
        path = path.split("?", 1)[0]
        if path.startswith("/"):
            problems.append("%s: absolute link %r (use a relative one)" % (page, url))
            continue
        target = os.path.normpath(os.path.join(here, path)) if path else os.path.join(book, page)
        if os.path.isdir(target):
            target = os.path.join(target, "index.html")
        if not os.path.exists(target):
            problems.append("%s: broken link %r (no %s)" % (page, url, os.path.relpath(target, book)))
            continue
        if frag and target.endswith(".html") and frag not in ids_of(target):
            problems.append("%s: broken anchor %r (no id %r in %s)"
                            % (page, url, frag, os.path.relpath(target, book)))


def check_math_structure(page, raw, problems):
    m = MAIN_RE.search(raw)
    body = m.group(1) if m else raw
    # Placeholders keep $`code`$ from turning into a `$$`.
    body = NOMATH_RE.sub("\0", STRIP_RE.sub("\0", body))
    for rx in MATH_REGION_RES:
        for mm in rx.finditer(body):
            if "<" in mm.group(1):
                tag = re.search(r"<[^>]*>", mm.group(1))
                snippet = norm(mm.group(0).replace("\0", "[code]"))[:120]
                problems.append("%s: HTML tag %s inside maths, Markdown mangled it: %s"
                                % (page, tag.group(0) if tag else "<", snippet))
        body = rx.sub(" ", body)


def check_html(book, src):
    problems = []
    pages = []
    for dirpath, dirnames, filenames in os.walk(src):
        dirnames[:] = sorted(d for d in dirnames if d != "theme")
        for f in sorted(filenames):
            if f.endswith(".md") and not (dirpath == src and f == "SUMMARY.md"):
                pages.append(os.path.relpath(os.path.join(dirpath, f), src))
    for md in pages:
        page = page_for(md)
        out = os.path.join(book, page)
        if not os.path.exists(out):
            problems.append("%s: no page %s in the book (is it listed in SUMMARY.md?)" % (md, page))
            continue
        with open(os.path.join(src, md), encoding="utf-8") as f:
            source = f.read()
        with open(out, encoding="utf-8") as f:
            raw = f.read()
        try:
            formulas = mdbook_tex.find_math(source)
        except mdbook_tex.TexError as e:
            problems.append("%s: %s" % (md, e))
            continue
        tc = TextCollector(only_main=True)
        tc.feed(raw)
        text = squash(tc.text())
        for left, tex, right, line in formulas:
            if squash(left + tex + right) not in text:
                problems.append("%s:%d: formula did not survive Markdown into %s: %s"
                                % (md, line, page, norm(left + tex + right)[:120]))
    for dirpath, dirnames, filenames in os.walk(book):
        rel = os.path.relpath(dirpath, book)
        if rel == "." :
            dirnames[:] = sorted(d for d in dirnames if d not in ("api", "theme", "css", "fonts"))
        for f in sorted(filenames):
            if not f.endswith(".html") or (rel == "." and f == "404.html"):
                continue
            page = os.path.normpath(os.path.join(rel, f))
            with open(os.path.join(book, page), encoding="utf-8") as fh:
                raw = fh.read()
            check_links(book, page, raw, problems)
            check_math_structure(page, raw, problems)
    return problems, len(pages)


# ------------------------------------------------------------------ dom

LEFTOVER_RE = re.compile(r"\$|\\\(|\\\[")


MEASURED_RE = re.compile(r'<html[^>]*data-overflow-measured="(\d+)"')
ANNOTATION_RE = re.compile(r'<annotation encoding="application/x-tex">(.*?)</annotation>', re.S)


def check_overflow(raw, label):
    """Display formulas wider than their box, as marked by screenshot-book.sh's probe."""
    if not MEASURED_RE.search(raw):
        return ["%s: the overflow probe did not run (no data-overflow-measured)" % label]
    problems = []
    for m in re.finditer(r'data-overflow="(\d+)(?:&gt;|>)(\d+)"', raw):
        content, box = int(m.group(1)), int(m.group(2))
        tex = ANNOTATION_RE.search(raw, m.end())
        what = norm(html.unescape(tex.group(1)))[:70] if tex else "?"
        problems.append("%s: display formula %dpx wide in a %dpx box (runs off the page): %s..."
                        % (label, content, box, what))
    return problems


def check_dom(path, minimum, label, overflow=False):
    with open(path, encoding="utf-8", errors="replace") as f:
        raw = f.read()
    tc = TextCollector(skip_classes={"katex", "katex-display", "katex-error", "nomath", "math-display"})
    tc.feed(raw)
    problems = []
    n = tc.classes.get("katex", 0)
    if n < minimum:
        problems.append("%s: %d KaTeX formulas rendered, expected at least %d" % (label, n, minimum))
    errs = re.findall(r'<span class="katex-error"[^>]*title="([^"]*)"', raw)
    for e in errs:
        problems.append("%s: KaTeX could not parse a formula: %s" % (label, html.unescape(e)[:160]))
    text = tc.text()
    for m in LEFTOVER_RE.finditer(text):
        ctx = norm(text[max(0, m.start() - 40):m.end() + 40])
        problems.append("%s: unrendered maths delimiter %r in: ...%s..." % (label, m.group(0), ctx))
    if overflow:
        problems.extend(check_overflow(raw, label))
    return problems, n


# ------------------------------------------------------------------ rustdoc lint

DOC_LINE_RE = re.compile(r"^\s*//(?:/(?!/)|!)\s?(.*)$")
# Inside $...$ in a doc comment, rustdoc's Markdown would eat or reinterpret these.
RUSTDOC_HAZARDS = [
    (re.compile(r"\\[!-/:-@\[-`{-~]"), "a backslash before punctuation (\\\\ \\, \\{ ...) loses the backslash"),
    (re.compile(r"\*"), "'*' may become emphasis"),
    (re.compile(r"(?:^|[^A-Za-z0-9])_"), "'_' after a non-alphanumeric (e.g. '}_i', ')_i') may become emphasis"),
    (re.compile(r"[\[\]]"), "'[...]' may become an (intra-doc) link"),
    (re.compile(r"<"), "'<' may start an HTML tag"),
    (re.compile(r"&[A-Za-z#]"), "'&name;' is an HTML entity"),
]


def rustdoc_docs(path):
    """Yield (first_line, text) for each run of /// or //! lines."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    run, start = [], None
    for k, ln in enumerate(lines + [""], 1):
        m = DOC_LINE_RE.match(ln)
        if m:
            if not run:
                start = k
            run.append(m.group(1))
        elif run:
            yield start, "\n".join(run) + "\n"
            run = []


def lint_rustdoc(paths):
    problems, nformulas = [], 0
    files = []
    for p in paths:
        if os.path.isdir(p):
            for dirpath, dirnames, filenames in os.walk(p):
                dirnames.sort()
                files.extend(os.path.join(dirpath, f) for f in sorted(filenames) if f.endswith(".rs"))
        else:
            files.append(p)
    for path in files:
        for start, text in rustdoc_docs(path):
            try:
                formulas = mdbook_tex.find_math(text, with_kind=True)
            except mdbook_tex.TexError as e:
                problems.append("%s:%d: %s" % (path, start, e))
                continue
            for kind, left, tex, right, line in formulas:
                nformulas += 1
                if kind == "fence":
                    continue  # ```math: verbatim, always safe
                for rx, why in RUSTDOC_HAZARDS:
                    if rx.search(tex):
                        problems.append("%s:%d: %s in %s; write it as $`...`$ (inline) or in a "
                                        "```math block (display)"
                                        % (path, start + line - 1, why, norm(left + tex + right)[:80]))
                        break
    return problems, nformulas


def main(argv):
    if len(argv) >= 4 and argv[1] == "html":
        problems, npages = check_html(os.path.abspath(argv[2]), os.path.abspath(argv[3]))
        what = "book: %d source pages" % npages
    elif len(argv) >= 3 and argv[1] == "rustdoc-lint":
        problems, n = lint_rustdoc(argv[2:])
        what = "rustdoc maths: %d $-delimited formulas linted" % n
    elif len(argv) >= 3 and argv[1] == "dom":
        minimum, label, overflow = 1, argv[2], False
        rest = argv[3:]
        while rest:
            if rest[0] == "--overflow":
                overflow, rest = True, rest[1:]
            elif rest[0] == "--min":
                minimum, rest = int(rest[1]), rest[2:]
            elif rest[0] == "--label":
                label, rest = rest[1], rest[2:]
            else:
                sys.stderr.write("check_book.py: unknown argument %r\n" % rest[0])
                return 2
        problems, n = check_dom(argv[2], minimum, label, overflow)
        what = "%s: %d KaTeX formulas" % (label, n)
    else:
        sys.stderr.write(__doc__)
        return 2
    for p in problems:
        sys.stderr.write("check_book: %s\n" % p)
    if problems:
        sys.stderr.write("check_book: %s, %d problem(s)\n" % (what, len(problems)))
        return 1
    print("check_book: %s, OK" % what)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
