#!/usr/bin/env bash
# CI entry point for the derivation book and the API docs.
#
#   bash scripts/check-docs.sh
#
# 1. scripts/install-tools.sh (pinned mdbook; chromium too when
#    SKEWWIND_REQUIRE_CHROMIUM is set);
# 2. unit tests of the TeX preprocessor;
# 3. scripts/build-book.sh (rustdoc + book + static checks);
# 4. DOM check that KaTeX rendered, on one book page and one rustdoc page,
#    with headless chromium. Without chromium this step is skipped with a
#    message, unless SKEWWIND_REQUIRE_CHROMIUM is set, which makes it an error.
# Pages checked: $SKEWWIND_DOM_BOOK_PAGE (default AUTHORING.html, the page of
# maths examples) and $SKEWWIND_DOM_API_PAGE (default api/skewwind/index.html:
# the crate docs must keep at least one formula).
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

book_page="${SKEWWIND_DOM_BOOK_PAGE:-AUTHORING.html}"
api_page="${SKEWWIND_DOM_API_PAGE:-api/skewwind/index.html}"

echo "== install tools"
if [ -n "${SKEWWIND_REQUIRE_CHROMIUM:-}" ]; then
    bash scripts/install-tools.sh --with-chromium
else
    bash scripts/install-tools.sh
fi

echo "== preprocessor unit tests"
PYTHONDONTWRITEBYTECODE=1 python3 -m unittest discover -s scripts -p 'test_*.py'

echo "== build book"
bash scripts/build-book.sh

echo "== rendered maths (DOM check)"
if command -v "${CHROMIUM:-chromium}" >/dev/null || command -v chromium-browser >/dev/null; then
    bash scripts/screenshot-book.sh --check-dom "$book_page" --min 10
    bash scripts/screenshot-book.sh --check-dom "$api_page" --min 1
elif [ -n "${SKEWWIND_REQUIRE_CHROMIUM:-}" ]; then
    echo "check-docs: SKEWWIND_REQUIRE_CHROMIUM is set but chromium is not installed" >&2
    exit 1
else
    echo "check-docs: SKIPPED the DOM check: chromium is not installed"
    echo "check-docs: (bash scripts/install-tools.sh --with-chromium, or set SKEWWIND_REQUIRE_CHROMIUM=1 to make this an error)"
fi
echo "check-docs: OK"
