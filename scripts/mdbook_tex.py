#!/usr/bin/env python3
"""mdBook preprocessor that protects TeX from the Markdown parser.

mdBook's Markdown parser (pulldown-cmark, math extension off) treats the
inside of `$...$` as ordinary text: `\\` becomes `\`, `\,` becomes `,`,
`\{` becomes `{`, `\(` becomes `(`, `a*b*c` and `(x)_i ... y_{j}` turn into
emphasis, `'` into a curly quote. KaTeX then renders something else, or
nothing. This preprocessor finds every formula in a chapter and
backslash-escapes each ASCII punctuation character inside it; CommonMark
turns an escaped punctuation character back into itself, so the HTML holds
the TeX exactly as written, ready for KaTeX auto-render in the browser.

What counts as a formula (the authoring rules, see derivations/AUTHORING.md):

* ``$$ ... $$`` display maths (may span lines, no blank line inside);
* ``\\[ ... \\]`` display maths, ``\\( ... \\)`` inline maths;
* ``$...$`` inline maths, with pandoc's rule: the opening ``$`` is followed
  by a non-space, the closing ``$`` is preceded by a non-space and not
  followed by a digit, both in the same paragraph;
* a fenced code block with the info string ``math`` (turned into ``$$``).

Everything else is copied unchanged: fenced code blocks, inline code spans
(so ``$`x`$`` reaches the browser as code and skewwind-math.js renders it),
raw HTML blocks and comments. A dollar that does not open a formula, and an
escaped ``\\$``, becomes ``<span class="nomath">$</span>``, which
auto-render skips, so a lone dollar never pairs up with another one.

Unclosed ``$$``, ``\\[`` or ``\\(`` and blank lines inside display maths are
errors: the preprocessor exits non-zero and mdbook build fails.

Used as `python3 scripts/mdbook_tex.py` by book.toml; also importable:
scripts/check_book.py uses `find_math` to check the built HTML.
"""

import json
import re
import sys

PUNCT = frozenset("!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~")
NOMATH_DOLLAR = '<span class="nomath">$</span>'

# Fences may sit in list items (indented) and block quotes ("> ```").
FENCE_RE = re.compile(r"^(?P<indent>[ \t]*(?:>[ \t]?)*[ \t]*)(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
# CommonMark HTML blocks: type 1 (raw until the closing tag), 2 (comment),
# 6 (block-level tag, until a blank line), 7 (a lone complete tag on its line).
HTML_RAW_RE = re.compile(r"^ {0,3}<(pre|script|style|textarea)(?:[\s>]|$)", re.IGNORECASE)
HTML_TYPE6_RE = re.compile(
    r"^ {0,3}</?(?:address|article|aside|base|basefont|blockquote|body|caption|center|col"
    r"|colgroup|dd|details|dialog|dir|div|dl|dt|fieldset|figcaption|figure|footer|form|frame"
    r"|frameset|h[1-6]|head|header|hr|html|iframe|legend|li|link|main|menu|menuitem|nav"
    r"|noframes|ol|optgroup|option|p|param|search|section|summary|table|tbody|td|tfoot|th"
    r"|thead|title|tr|track|ul)(?:[\s/>]|$)", re.IGNORECASE)
HTML_TYPE7_RE = re.compile(
    r"^ {0,3}(?:<[A-Za-z][A-Za-z0-9-]*(?:\s+[A-Za-z_:][\w.:-]*(?:\s*=\s*(?:\"[^\"]*\"|'[^']*'"
    r"|[^\s\"'=<>`]+))?)*\s*/?>|</[A-Za-z][A-Za-z0-9-]*\s*>)\s*$")
QUOTE_PREFIX_RE = re.compile(r"^[ \t]*(?:>[ \t]?)+")
BLANK_RE = re.compile(r"\n[ \t]*\n")


class TexError(Exception):
    pass


def escape_tex(tex):
    """Backslash-escape ASCII punctuation; strip trailing blanks of each line
    (two trailing spaces would be a Markdown hard line break)."""
    lines = tex.split("\n")
    lines = [ln.rstrip(" \t") if k < len(lines) - 1 else ln for k, ln in enumerate(lines)]
    return "".join("\\" + c if c in PUNCT else c for c in "\n".join(lines))


def _split_quoted(raw, quoted):
    """Continuation lines of a formula inside a block quote start with the
    quote markers ('> '); return [(prefix, tex_line)]."""
    out = []
    for k, ln in enumerate(raw.split("\n")):
        m = QUOTE_PREFIX_RE.match(ln) if (quoted and k > 0) else None
        out.append((m.group(0), ln[m.end():]) if m else ("", ln))
    return out


def clean_tex(raw, quoted):
    """The TeX of a formula as KaTeX will see it (quote markers removed)."""
    return "\n".join(t for _, t in _split_quoted(raw, quoted))


def escape_formula(raw, quoted):
    parts = _split_quoted(raw, quoted)
    lines = []
    for k, (prefix, t) in enumerate(parts):
        if k < len(parts) - 1:
            t = t.rstrip(" \t")
        lines.append(prefix + "".join("\\" + c if c in PUNCT else c for c in t))
    return "\n".join(lines)


# ---------------------------------------------------------------- blocks

def split_blocks(text):
    """Yield (kind, text, first_line) with kind in 'md', 'code', 'math', 'raw'."""
    lines = text.splitlines(keepends=True)
    i, n = 0, len(lines)
    buf, buf_start = [], 1
    prev_blank = True

    def flush():
        nonlocal buf
        if buf:
            yield_list.append(("md", "".join(buf), buf_start))
            buf = []

    yield_list = []
    while i < n:
        line = lines[i]
        m = FENCE_RE.match(line.rstrip("\r\n"))
        if m and not (m.group("fence")[0] == "`" and "`" in m.group("info")):
            flush()
            fence, indent = m.group("fence"), m.group("indent")
            info = m.group("info").strip()
            start = i
            i += 1
            close = re.compile(r"^[ \t]*(?:>[ \t]?)*[ \t]*" + re.escape(fence[0])
                               + "{" + str(len(fence)) + r",}[ \t]*$")
            body = []
            while i < n and not close.match(lines[i].rstrip("\r\n")):
                body.append(lines[i])
                i += 1
            closing = lines[i] if i < n else ""
            i += 1
            if info.split()[:1] == ["math"]:
                yield_list.append(("math", (indent, "".join(body)), start + 1))
            else:
                yield_list.append(("code", line + "".join(body) + closing, start + 1))
            buf_start = i + 1
            prev_blank = False
            continue
        stripped = line.strip()
        is_html = (line.lstrip(" ").startswith("<!--") or HTML_RAW_RE.match(line)
                   or HTML_TYPE6_RE.match(line) or (prev_blank and HTML_TYPE7_RE.match(line)))
        if is_html:
            flush()
            start = i
            raw = HTML_RAW_RE.match(line)
            if line.lstrip(" ").startswith("<!--"):
                end = lambda s: "-->" in s
            elif raw:
                tag = raw.group(1).lower()
                end = lambda s, tag=tag: ("</" + tag) in s.lower()
            else:
                end = None
            chunk = []
            while i < n:
                chunk.append(lines[i])
                i += 1
                if end is not None:
                    if end(lines[i - 1]):
                        break
                elif i < n and lines[i].strip() == "":
                    break
            yield_list.append(("raw", "".join(chunk), start + 1))
            buf_start = i + 1
            prev_blank = False
            continue
        if not buf:
            buf_start = i + 1
        buf.append(line)
        prev_blank = stripped == ""
        i += 1
    flush()
    return yield_list


# ---------------------------------------------------------------- inline scan

def _paragraph_end(text, i):
    m = BLANK_RE.search(text, i)
    return m.start() if m else len(text)


def _code_span_end(text, i):
    """text[i] == '`'. Return index after the closing run, or None."""
    j = i
    while j < len(text) and text[j] == "`":
        j += 1
    run = j - i
    stop = _paragraph_end(text, j)
    k = j
    while k < stop:
        if text[k] == "`":
            m = k
            while m < len(text) and text[m] == "`":
                m += 1
            if m - k == run:
                return m
            k = m
        else:
            k += 1
    return None


def _find_closing(text, start, token, stop):
    """Find `token` at or after start, before stop, skipping backslash pairs."""
    k = start
    while k < stop:
        if text.startswith(token, k):
            return k
        k += 2 if text[k] == "\\" else 1
    return None


def _inline_dollar_end(text, i):
    """text[i] == '$' opening inline maths? Return index of closing '$'."""
    if i + 1 >= len(text) or text[i + 1].isspace():
        return None
    stop = _paragraph_end(text, i)
    k = i + 1
    while k < stop:
        c = text[k]
        if c == "\\":
            k += 2
            continue
        if c == "$":
            if text[k - 1].isspace():
                return None
            if k + 1 < len(text) and text[k + 1].isdigit():
                return None
            return k
        k += 1
    return None


def scan_inline(text, line0=1):
    """Split an md block into ('text', s) and ('math', left, raw, right, line, quoted)."""
    out = []
    i, n = 0, len(text)
    plain = []

    def line_of(pos):
        return line0 + text.count("\n", 0, pos)

    def quoted(pos):
        start = text.rfind("\n", 0, pos) + 1
        return QUOTE_PREFIX_RE.match(text[start:pos]) is not None

    def emit_plain():
        if plain:
            out.append(("text", "".join(plain)))
            plain.clear()

    while i < n:
        c = text[i]
        if c == "\\" and i + 1 < n:
            nxt = text[i + 1]
            if nxt in "([":
                right = "\\)" if nxt == "(" else "\\]"
                stop = _paragraph_end(text, i)
                j = _find_closing(text, i + 2, right, stop)
                if j is None:
                    if _find_closing(text, i + 2, right, n) is not None:
                        raise TexError("line %d: blank line inside \\%s ... %s" % (line_of(i), nxt, right))
                    raise TexError("line %d: unclosed \\%s (expected %s)" % (line_of(i), nxt, right))
                emit_plain()
                out.append(("math", "\\" + nxt, text[i + 2:j], right, line_of(i), quoted(i)))
                i = j + 2
                continue
            if nxt == "$":
                plain.append(NOMATH_DOLLAR)
            else:
                plain.append(text[i:i + 2])
            i += 2
            continue
        if c == "`":
            end = _code_span_end(text, i)
            if end is None:
                j = i
                while j < n and text[j] == "`":
                    j += 1
                plain.append(text[i:j])
                i = j
            else:
                plain.append(text[i:end])
                i = end
            continue
        if c == "$":
            if text.startswith("$$", i):
                stop = _paragraph_end(text, i)
                j = _find_closing(text, i + 2, "$$", stop)
                if j is None:
                    if _find_closing(text, i + 2, "$$", n) is not None:
                        raise TexError("line %d: blank line inside $$ ... $$" % line_of(i))
                    raise TexError("line %d: unclosed $$" % line_of(i))
                emit_plain()
                out.append(("math", "$$", text[i + 2:j], "$$", line_of(i), quoted(i)))
                i = j + 2
                continue
            if i + 1 < n and text[i + 1] == "`":
                end = _code_span_end(text, i + 1)
                if end is not None and end < n and text[end] == "$":
                    # $`...`$ : leave for skewwind-math.js
                    plain.append(text[i:end + 1])
                    i = end + 1
                    continue
            j = _inline_dollar_end(text, i)
            if j is None:
                plain.append(NOMATH_DOLLAR)
                i += 1
                continue
            emit_plain()
            out.append(("math", "$", text[i + 1:j], "$", line_of(i), quoted(i)))
            i = j + 1
            continue
        plain.append(c)
        i += 1
    emit_plain()
    return out


# ---------------------------------------------------------------- public API

def fence_math_lines(indent, body):
    """The TeX lines of a ```math fence: no blank lines, no quote markers."""
    out = []
    for ln in body.split("\n"):
        if ">" in indent:
            m = QUOTE_PREFIX_RE.match(ln)
            ln = ln[m.end():] if m else ln
        ln = ln.strip()
        if ln:
            out.append(ln)
    return out


def find_math(text, with_kind=False):
    """All formulas of a chapter: list of (left, tex, right, line), or of
    (kind, left, tex, right, line) with kind 'fence' (```math) or 'span'."""
    found = []
    for kind, block, line0 in split_blocks(text):
        if kind == "md":
            for p in scan_inline(block, line0):
                if p[0] == "math":
                    _, left, raw, right, line, quoted = p
                    found.append(("span", left, clean_tex(raw, quoted), right, line))
        elif kind == "math":
            found.append(("fence", "$$", "\n".join(fence_math_lines(*block)), "$$", line0))
    return found if with_kind else [f[1:] for f in found]


def protect(text):
    """Return the chapter text with every formula escaped for Markdown."""
    out = []
    for kind, block, line0 in split_blocks(text):
        if kind == "md":
            for piece in scan_inline(block, line0):
                if piece[0] == "text":
                    out.append(piece[1])
                else:
                    _, left, raw, right, _line, quoted = piece
                    body = escape_formula(raw, quoted)
                    if left.startswith("\\"):  # \( \[ must survive Markdown too
                        left, right = "\\" + left, "\\" + right
                    out.append(left + body + right)
        elif kind == "math":
            indent = block[0]
            inner = "".join(indent + escape_tex(ln) + "\n" for ln in fence_math_lines(*block))
            out.append(indent + "$$\n" + inner + indent + "$$\n")
        else:
            out.append(block)
    return "".join(out)


def _walk(items, errors):
    for item in items:
        if not isinstance(item, dict):
            continue
        ch = item.get("Chapter")
        if not isinstance(ch, dict):
            continue
        if isinstance(ch.get("content"), str):
            try:
                ch["content"] = protect(ch["content"])
            except TexError as e:
                errors.append("%s: %s" % (ch.get("source_path") or ch.get("name"), e))
        _walk(ch.get("sub_items") or [], errors)


def main(argv):
    if len(argv) > 1 and argv[1] == "supports":
        return 0 if len(argv) > 2 and argv[2] == "html" else 1
    if len(argv) > 1 and argv[1] == "--protect":  # debugging aid: file -> stdout
        with open(argv[2], encoding="utf-8") as f:
            sys.stdout.write(protect(f.read()))
        return 0
    context, book = json.load(sys.stdin)
    items = book.get("items", book.get("sections", []))
    errors = []
    _walk(items, errors)
    if errors:
        for e in errors:
            sys.stderr.write("mdbook_tex: %s\n" % e)
        return 1
    json.dump(book, sys.stdout)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
