#!/usr/bin/env bash
# Re-vendor KaTeX from the npm registry (maintainers only; the result is committed).
#
#   bash scripts/vendor-katex.sh [VERSION]     # default: the pinned version below
#
# Layout produced (see derivations/AUTHORING.md, "Tooling"):
#   theme/katex/katex.min.css, katex.min.js, contrib/auto-render.min.js, LICENSE, VERSION
#       -> loaded by book.toml (additional-css / additional-js) and copied into rustdoc output
#   derivations/theme/katex/fonts/*
#       -> copied by mdBook as ordinary static files to docs/book/theme/katex/fonts/,
#          i.e. right next to the CSS, which references them as url(fonts/...)
set -euo pipefail

KATEX_VERSION="${1:-0.19.1}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v npm >/dev/null || { echo "vendor-katex: npm is required" >&2; exit 1; }

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && npm pack --silent "katex@${KATEX_VERSION}" >/dev/null && tar xzf katex-*.tgz)
dist="$tmp/package/dist"
got="$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$tmp/package/package.json" | head -n1)"
[ "$got" = "$KATEX_VERSION" ] || { echo "vendor-katex: asked for $KATEX_VERSION, got $got" >&2; exit 1; }

css_js="$ROOT/theme/katex"
fonts="$ROOT/derivations/theme/katex/fonts"
rm -rf "$css_js/katex.min.css" "$css_js/katex.min.js" "$css_js/contrib" "$fonts"
mkdir -p "$css_js/contrib" "$fonts"
cp "$dist/katex.min.css" "$dist/katex.min.js" "$css_js/"
cp "$dist/contrib/auto-render.min.js" "$css_js/contrib/"
cp "$dist"/fonts/* "$fonts/"
cp "$tmp/package/LICENSE" "$css_js/LICENSE"
echo "$KATEX_VERSION" > "$css_js/VERSION"
echo "vendored KaTeX $KATEX_VERSION into theme/katex/ and derivations/theme/katex/fonts/"
