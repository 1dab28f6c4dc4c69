#!/usr/bin/env bash
# Build the derivation book with the API reference inside it, then check it.
#
#   bash scripts/build-book.sh            # -> docs/book/index.html, docs/book/api/skewwind/
#
# Steps (any failure exits non-zero):
#   1. rustdoc with offline KaTeX (scripts/rustdoc-katex.sh) into <target>/doc;
#   2. mdbook build into docs/book (mdBook empties that directory first);
#   3. copy <target>/doc to docs/book/api, where book pages link to it
#      (api/skewwind/... from top-level pages, ../api/skewwind/... from generated/);
#   4. scripts/check_book.py html: every source page built, no broken link or
#      anchor (including links into api/), every formula intact after Markdown.
# The book's maths render in the browser; the DOM check that proves it is
# scripts/screenshot-book.sh --check-dom (run by scripts/check-docs.sh).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
BOOK="$ROOT/docs/book"

command -v mdbook >/dev/null || { echo "build-book: mdbook not found; run: bash scripts/install-tools.sh" >&2; exit 1; }
command -v python3 >/dev/null || { echo "build-book: python3 not found (needed by the TeX preprocessor and checks)" >&2; exit 1; }

echo "== rustdoc (with KaTeX)" >&2
doc="$(bash scripts/rustdoc-katex.sh | tail -n 1)"
[ -f "$doc/skewwind/index.html" ] || { echo "build-book: rustdoc produced no $doc/skewwind/index.html" >&2; exit 1; }

echo "== mdbook build" >&2
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if ! mdbook build 2>&1 | tee "$log" >&2; then
    echo "build-book: mdbook build failed" >&2
    exit 1
fi
# mdBook only warns about some problems (bad HTML, unknown config keys...); here they are errors.
if grep -E '^\s*(WARN|ERROR)|\[(WARN|ERROR)\]' "$log" >/dev/null; then
    echo "build-book: mdbook build printed warnings or errors (see above)" >&2
    exit 1
fi

echo "== api reference -> docs/book/api" >&2
rm -rf "$BOOK/api"
cp -r "$doc" "$BOOK/api"

echo "== checks" >&2
python3 scripts/check_book.py html "$BOOK" "$ROOT/derivations"
echo "book: $BOOK/index.html"
