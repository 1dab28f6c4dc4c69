#!/usr/bin/env bash
# Build rustdoc with offline KaTeX maths.
#
#   bash scripts/rustdoc-katex.sh [--manifest-path PATH/Cargo.toml] [extra cargo doc args]
#
# Lints the maths of the crate's doc comments (check_book.py rustdoc-lint),
# runs `cargo doc --no-deps` with docs/katex-header.html as --html-in-header,
# then copies the vendored KaTeX (theme/katex + derivations/theme/katex/fonts)
# and theme/skewwind-math.js into <target dir>/doc/katex/, where the header's
# loader finds them from any page depth. Prints the doc directory on stdout
# (last line). Works for any crate: --manifest-path points cargo elsewhere.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HEADER="$ROOT/docs/katex-header.html"

manifest="$ROOT/Cargo.toml"
args=()
while [ $# -gt 0 ]; do
    case "$1" in
        --manifest-path) manifest="$2"; shift 2 ;;
        --manifest-path=*) manifest="${1#*=}"; shift ;;
        *) args+=("$1"); shift ;;
    esac
done

case "$HEADER" in
    *[[:space:]]*) echo "rustdoc-katex: path contains whitespace, RUSTDOCFLAGS cannot carry it: $HEADER" >&2; exit 1 ;;
esac
for f in "$HEADER" "$ROOT/theme/katex/katex.min.css" "$ROOT/theme/katex/katex.min.js" \
         "$ROOT/theme/katex/contrib/auto-render.min.js" "$ROOT/theme/skewwind-math.js" \
         "$ROOT/derivations/theme/katex/fonts/KaTeX_Main-Regular.woff2"; do
    [ -f "$f" ] || { echo "rustdoc-katex: missing $f" >&2; exit 1; }
done

# rustdoc has no TeX preprocessor: reject formulas its Markdown would mangle.
python3 "$ROOT/scripts/check_book.py" rustdoc-lint "$(dirname "$manifest")/src" >&2

# Broken intra-doc links are errors: the book links into these pages.
export RUSTDOCFLAGS="--html-in-header $HEADER -D rustdoc::broken_intra_doc_links ${SKEWWIND_EXTRA_RUSTDOCFLAGS:-}"
cargo doc --no-deps --manifest-path "$manifest" ${args[@]+"${args[@]}"} >&2

target_dir="$(cargo metadata --format-version 1 --no-deps --manifest-path "$manifest" \
    | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')"
doc="$target_dir/doc"
[ -d "$doc" ] || { echo "rustdoc-katex: no $doc after cargo doc" >&2; exit 1; }

rm -rf "$doc/katex"
mkdir -p "$doc/katex/contrib"
cp "$ROOT/theme/katex/katex.min.css" "$ROOT/theme/katex/katex.min.js" \
   "$ROOT/theme/katex/LICENSE" "$ROOT/theme/skewwind-math.js" "$doc/katex/"
cp "$ROOT/theme/katex/contrib/auto-render.min.js" "$doc/katex/contrib/"
cp -r "$ROOT/derivations/theme/katex/fonts" "$doc/katex/fonts"
echo "$doc"
