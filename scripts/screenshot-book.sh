#!/usr/bin/env bash
# Look at a built page the way a reader does, with headless Chromium (file://, no server).
#
#   bash scripts/screenshot-book.sh PAGE OUT.png               # screenshot, 1200x1600
#   bash scripts/screenshot-book.sh --check-dom PAGE [--min N]  # assert maths rendered
#   bash scripts/screenshot-book.sh --check-dom --all [--min PAGE=N]... [--with-print]
#
# PAGE is a path relative to docs/book (frames.html, api/skewwind/index.html),
# any other file path, or a file:// URL. SHOT_WINDOW_SIZE=W,H (default
# 1200,1600) makes a taller picture, e.g. 1200,6000 for a whole long page. --check-dom dumps the DOM after the
# page's scripts ran (--dump-dom) and runs scripts/check_book.py dom on it: at
# least N (default 1) class="katex" elements, no katex-error, no leftover $
# or \( in the visible text, and no display formula (.katex-display) wider than
# its box (it would run off the page): the DOM is taken from a copy of the page
# beside it with a measuring script appended, which marks each overflowing
# display with data-overflow="CONTENT>BOX" (CSS px at the window width).
# --all runs that check on every page of the built book in one Chromium (about
# 1 s a page): docs/book/*.html, docs/book/generated/*.html, and the rustdoc
# pages under docs/book/api/skewwind/ that hold display maths (a ```math block
# or $$). A harness page loads each in an iframe of the window's size and
# measures it like the single-page probe (same widths, to the pixel). Each
# page needs at least 0 formulas unless --min PAGE=N (PAGE as listed, e.g.
# costa3d-turbulence.html) sets a floor. print.html, the concatenation of the
# book pages (3000+ formulas, +45 s), is skipped: it passes when they pass;
# --with-print checks it too. The problems of every page are printed; the
# exit status is 1 if any page failed, 2 on a bad argument.
# Chromium: Debian's `chromium` (install with scripts/install-tools.sh
# --with-chromium) or $CHROMIUM.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BOOK="$ROOT/docs/book"

usage() { sed -n '2,28p' "$0" >&2; exit 2; }

mode=shot
all=""
with_print=""
declare -A mins=()
if [ "${1:-}" = "--check-dom" ]; then mode=dom; shift; fi
if [ "$mode" = dom ] && [ "${1:-}" = "--all" ]; then all=1; shift; fi
page=""
if [ -z "$all" ]; then
    [ $# -ge 1 ] || usage
    page="$1"; shift
fi
out=""
min=1
if [ "$mode" = shot ]; then
    [ $# -eq 1 ] || usage
    out="$1"
elif [ -z "$all" ]; then
    while [ $# -gt 0 ]; do
        case "$1" in
            --min) [ $# -ge 2 ] || usage; min="$2"; shift 2 ;;
            *) usage ;;
        esac
    done
else
    while [ $# -gt 0 ]; do
        case "$1" in
            --min)
                [ $# -ge 2 ] || usage
                case "$2" in
                    *=*) mins["${2%=*}"]="${2##*=}" ;;
                    *) echo "screenshot-book: --all takes --min PAGE=N, not --min $2" >&2; exit 2 ;;
                esac
                shift 2 ;;
            --with-print) with_print=1; shift ;;
            *) usage ;;
        esac
    done
fi

chromium="${CHROMIUM:-}"
if [ -z "$chromium" ]; then
    chromium="$(command -v chromium || command -v chromium-browser || true)"
fi
[ -n "$chromium" ] || { echo "screenshot-book: chromium not found (bash scripts/install-tools.sh --with-chromium)" >&2; exit 1; }

profile="$(mktemp -d)"
log="$(mktemp)"
dom="$(mktemp)"
probe=""
trap 'rm -rf "$profile" "$log" "$dom" ${probe:+"$probe"}' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --disable-dev-shm-usage --hide-scrollbars --user-data-dir="$profile"
       --window-size="${SHOT_WINDOW_SIZE:-1200,1600}")
budget=5000      # virtual ms the page's scripts get before the dump or screenshot
wall=120         # real seconds before Chromium is killed

# resolve PAGE: sets $file (and fails if it does not exist)
resolve() {
    case "$1" in
        file://*) file="${1#file://}" ;;
        /*) file="$1" ;;
        *) if [ -e "$BOOK/$1" ]; then file="$BOOK/$1"; else file="$(pwd)/$1"; fi ;;
    esac
    [ -f "$file" ] || { echo "screenshot-book: no such page: $file (build it with scripts/build-book.sh)" >&2; exit 1; }
}

# run URL CHROMIUM-ARGS...: returns non-zero (with Chromium's log) when Chromium fails.
run() {
    local url="$1"; shift
    # Chromium logs harmless dbus noise on stderr; show the log only on failure.
    if ! timeout "$wall" "$chromium" "${flags[@]}" --virtual-time-budget="$budget" "$@" "$url" 2>"$log"; then
        cat "$log" >&2
        echo "screenshot-book: chromium failed on $url" >&2
        return 1
    fi
}

# dom_check FILE MIN: the DOM check of one page; returns non-zero when it fails.
dom_check() {
    local file="$1" min="$2" status=0
    # The measuring copy sits beside the page so its relative links (CSS, KaTeX) resolve.
    probe="$(dirname "$file")/.skewwind-domcheck-$$-$(basename "$file")"
    python3 - "$file" "$probe" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
html = open(src, encoding="utf-8").read()
probe = """<script>
(function () {
  function measure() {
    var ds = document.querySelectorAll(".katex-display");
    for (var i = 0; i < ds.length; i++) {
      var d = ds[i], box = d.clientWidth, content = d.scrollWidth;
      var k = d.querySelector(".katex-html");
      if (k) content = Math.max(content, Math.ceil(k.getBoundingClientRect().width));
      if (content > box + 1) d.setAttribute("data-overflow", content + ">" + box);
    }
    document.documentElement.setAttribute("data-overflow-measured", String(ds.length));
  }
  window.addEventListener("load", function () {
    var ready = document.fonts && document.fonts.ready ? document.fonts.ready : Promise.resolve();
    ready.then(function () { setTimeout(measure, 100); });
  });
})();
</script>
"""
i = html.rfind("</body>")
html = html[:i] + probe + html[i:] if i >= 0 else html + probe
open(dst, "w", encoding="utf-8").write(html)
PY
    : >"$dom"
    run "file://$probe" --dump-dom >"$dom" || status=1
    rm -f "$probe"; probe=""
    [ "$status" = 0 ] || return 1
    [ -s "$dom" ] || { cat "$log" >&2; echo "screenshot-book: empty DOM dump of $file" >&2; return 1; }
    python3 "$ROOT/scripts/check_book.py" dom "$dom" --min "$min" --label "${file#"$BOOK"/}" --overflow
}

if [ "$mode" = shot ]; then
    resolve "$page"
    url="file://$file"
    case "$out" in /*) ;; *) out="$(pwd)/$out" ;; esac
    rm -f "$out"
    run "$url" --screenshot="$out" >/dev/null || exit 1
    [ -s "$out" ] || { cat "$log" >&2; echo "screenshot-book: no screenshot written" >&2; exit 1; }
    echo "screenshot-book: $url -> $out"
elif [ -z "$all" ]; then
    resolve "$page"
    dom_check "$file" "$min"
else
    [ -d "$BOOK" ] || { echo "screenshot-book: no $BOOK (build it with scripts/build-book.sh)" >&2; exit 1; }
    [ -d "$BOOK/api/skewwind" ] || { echo "screenshot-book: no $BOOK/api/skewwind: build the book with scripts/build-book.sh (it copies rustdoc there)" >&2; exit 1; }
    pages=()
    for f in "$BOOK"/*.html "$BOOK"/generated/*.html; do
        [ -f "$f" ] || continue
        [ "$(basename "$f")" = print.html ] && [ -z "$with_print" ] && continue
        pages+=("${f#"$BOOK"/}")
    done
    # rustdoc: the pages with display maths (```math renders from class="language-math", or $$).
    while IFS= read -r f; do
        pages+=("${f#"$BOOK"/}")
    done < <(grep -rlE 'class="language-math|\$\$' "$BOOK/api/skewwind" --include='*.html' | LC_ALL=C sort)
    for p in "${!mins[@]}"; do
        found=""
        for q in "${pages[@]}"; do [ "$q" = "$p" ] && found=1 && break; done
        [ -n "$found" ] || { echo "screenshot-book: --min $p=${mins[$p]}: no such page among the checked ones" >&2; exit 2; }
    done
    # One Chromium for all pages: a harness page beside them loads each in an iframe of the
    # window's size, waits for its load event, its fonts and 100 ms (as the single-page
    # probe does), measures its displays the same way and keeps its DOM; Chromium dumps the
    # harness, and check_book.py checks each page's DOM. --allow-file-access-from-files
    # lets the harness read the frames' DOM (file:// pages are otherwise cross-origin).
    # Its measure() is the probe's of dom_check: change both together.
    harness="$BOOK/.skewwind-domcheck-$$-all.html"
    probe="$harness"
    split="$(mktemp -d)"
    trap 'rm -rf "$profile" "$log" "$dom" "$split" ${probe:+"$probe"}' EXIT
    size="${SHOT_WINDOW_SIZE:-1200,1600}"
    python3 - "$harness" "${size%,*}" "${size#*,}" "${pages[@]}" <<'PY'
import json, sys
dst, w, h, pages = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4:]
js = """
(function () {
  var pages = %s, W = %d, H = %d, i = 0;
  var out = document.getElementById("out");
  function measure(doc) {
    var ds = doc.querySelectorAll(".katex-display");
    for (var k = 0; k < ds.length; k++) {
      var d = ds[k], box = d.clientWidth, content = d.scrollWidth;
      var kh = d.querySelector(".katex-html");
      if (kh) content = Math.max(content, Math.ceil(kh.getBoundingClientRect().width));
      if (content > box + 1) d.setAttribute("data-overflow", content + ">" + box);
    }
    doc.documentElement.setAttribute("data-overflow-measured", String(ds.length));
  }
  function keep(page, html) {
    var div = document.createElement("div");
    div.setAttribute("data-page", page);
    div.hidden = true;
    div.textContent = html;
    out.appendChild(div);
  }
  function next() {
    if (i >= pages.length) {
      document.documentElement.setAttribute("data-all-done", String(i));
      return;
    }
    var page = pages[i];
    var f = document.createElement("iframe");
    f.style.cssText = "position:absolute;left:0;top:0;border:0;width:" + W + "px;height:" + H + "px";
    f.onload = function () {
      var doc = f.contentDocument;
      var done = function () {
        keep(page, doc ? doc.documentElement.outerHTML : "");
        f.parentNode.removeChild(f);
        i++;
        next();
      };
      if (!doc) { done(); return; }
      var ready = doc.fonts && doc.fonts.ready ? doc.fonts.ready : Promise.resolve();
      ready.then(function () { setTimeout(function () { measure(doc); done(); }, 100); });
    };
    f.src = page;
    document.body.appendChild(f);
  }
  next();
})();
""" % (json.dumps(pages), w, h)
with open(dst, "w", encoding="utf-8") as f:
    f.write('<!DOCTYPE html>\n<html><head><meta charset="utf-8"></head>'
            '<body style="margin:0"><div id="out"></div><script>' + js + '</script></body></html>\n')
PY
    budget=$((5000 + 2000 * ${#pages[@]}))
    wall=$((120 + 10 * ${#pages[@]}))
    run "file://$harness" --allow-file-access-from-files --dump-dom >"$dom" || exit 1
    rm -f "$harness"; probe=""
    python3 - "$dom" "$split" "${pages[@]}" <<'PY' || exit 1
import html, os, re, sys
dump, outdir, pages = sys.argv[1], sys.argv[2], sys.argv[3:]
raw = open(dump, encoding="utf-8", errors="replace").read()
got = {}
for m in re.finditer(r'<div data-page="([^"]*)" hidden="">(.*?)</div>', raw, re.S):
    got[html.unescape(m.group(1))] = html.unescape(m.group(2))
missing = [p for p in pages if p not in got]
if missing:
    sys.stderr.write("screenshot-book: --all: Chromium stopped before %d of %d pages were measured, "
                     "first %s\n" % (len(missing), len(pages), missing[0]))
    sys.exit(1)
for k, p in enumerate(pages):
    with open(os.path.join(outdir, "%04d.html" % k), "w", encoding="utf-8") as f:
        f.write(got[p])
PY
    failed=()
    k=0
    for p in "${pages[@]}"; do
        python3 "$ROOT/scripts/check_book.py" dom "$split/$(printf %04d "$k").html" \
            --min "${mins[$p]:-0}" --label "$p" --overflow || failed+=("$p")
        k=$((k + 1))
    done
    if [ ${#failed[@]} -gt 0 ]; then
        echo "screenshot-book: --all: ${#failed[@]} of ${#pages[@]} pages failed: ${failed[*]}" >&2
        exit 1
    fi
    echo "screenshot-book: --all: ${#pages[@]} pages OK"
fi
