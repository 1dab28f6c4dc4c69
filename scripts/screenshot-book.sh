#!/usr/bin/env bash
# Look at a built page the way a reader does, with headless Chromium (file://, no server).
#
#   bash scripts/screenshot-book.sh PAGE OUT.png               # screenshot, 1200x1600
#   bash scripts/screenshot-book.sh --check-dom PAGE [--min N]  # assert maths rendered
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
# Chromium: Debian's `chromium` (install with scripts/install-tools.sh
# --with-chromium) or $CHROMIUM.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BOOK="$ROOT/docs/book"

usage() { sed -n '2,16p' "$0" >&2; exit 2; }

mode=shot
if [ "${1:-}" = "--check-dom" ]; then mode=dom; shift; fi
[ $# -ge 1 ] || usage
page="$1"; shift
out=""
min=1
if [ "$mode" = shot ]; then
    [ $# -eq 1 ] || usage
    out="$1"
else
    while [ $# -gt 0 ]; do
        case "$1" in
            --min) min="$2"; shift 2 ;;
            *) usage ;;
        esac
    done
fi

chromium="${CHROMIUM:-}"
if [ -z "$chromium" ]; then
    chromium="$(command -v chromium || command -v chromium-browser || true)"
fi
[ -n "$chromium" ] || { echo "screenshot-book: chromium not found (bash scripts/install-tools.sh --with-chromium)" >&2; exit 1; }

case "$page" in
    file://*) file="${page#file://}" ;;
    /*) file="$page" ;;
    *) if [ -e "$BOOK/$page" ]; then file="$BOOK/$page"; else file="$(pwd)/$page"; fi ;;
esac
url="file://$file"
[ -f "$file" ] || { echo "screenshot-book: no such page: $file (build it with scripts/build-book.sh)" >&2; exit 1; }

profile="$(mktemp -d)"
log="$(mktemp)"
dom="$(mktemp)"
probe=""
trap 'rm -rf "$profile" "$log" "$dom" ${probe:+"$probe"}' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --disable-dev-shm-usage --hide-scrollbars --user-data-dir="$profile"
       --virtual-time-budget=5000 --window-size="${SHOT_WINDOW_SIZE:-1200,1600}")

run() {
    # Chromium logs harmless dbus noise on stderr; show the log only on failure.
    if ! timeout 120 "$chromium" "${flags[@]}" "$@" 2>"$log"; then
        cat "$log" >&2
        echo "screenshot-book: chromium failed on $url" >&2
        exit 1
    fi
}

if [ "$mode" = shot ]; then
    case "$out" in /*) ;; *) out="$(pwd)/$out" ;; esac
    rm -f "$out"
    run --screenshot="$out" "$url" >/dev/null
    [ -s "$out" ] || { cat "$log" >&2; echo "screenshot-book: no screenshot written" >&2; exit 1; }
    echo "screenshot-book: $url -> $out"
else
    # The measuring copy sits beside the page so its relative links (CSS, KaTeX) resolve.
    probe="$(dirname "$file")/.skewwind-domcheck-$$-$(basename "$file")"
    python3 - "$file" "$probe" <<'PY'
import sys
src, dst = sys.argv[1], sys.argv[2]
html = open(src, encoding="utf-8").read()
probe = '''<script>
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
'''
i = html.rfind("</body>")
html = html[:i] + probe + html[i:] if i >= 0 else html + probe
open(dst, "w", encoding="utf-8").write(html)
PY
    url="file://$probe"
    run --dump-dom "$url" >"$dom"
    [ -s "$dom" ] || { cat "$log" >&2; echo "screenshot-book: empty DOM dump" >&2; exit 1; }
    label="${file#"$BOOK"/}"
    python3 "$ROOT/scripts/check_book.py" dom "$dom" --min "$min" --label "$label" --overflow
fi
