#!/usr/bin/env bash
# Install the tools the derivation book needs. Idempotent; safe to re-run.
#
#   bash scripts/install-tools.sh                  # mdbook (pinned), checks python3
#   bash scripts/install-tools.sh --with-chromium  # also Debian's chromium, for
#                                                  # screenshots and the DOM check
#
# mdbook is built from crates.io with `cargo install --locked` (no prebuilt
# binaries are downloaded); a cold build takes about two minutes on 2 cores.
# KaTeX needs no install: it is vendored in theme/katex (scripts/vendor-katex.sh).
set -euo pipefail

MDBOOK_VERSION="0.5.4"

with_chromium=0
for arg in "$@"; do
    case "$arg" in
        --with-chromium) with_chromium=1 ;;
        -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
        *) echo "install-tools: unknown argument: $arg" >&2; exit 2 ;;
    esac
done

apt_updated=0
apt_install() {
    if ! command -v apt-get >/dev/null; then
        echo "install-tools: apt-get not available; install $* by hand" >&2
        return 1
    fi
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    if [ "$apt_updated" -eq 0 ]; then
        $sudo apt-get update -qq
        apt_updated=1
    fi
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$@"
}

# --- python3 (the TeX preprocessor and the checks; stdlib only)
if ! command -v python3 >/dev/null; then
    echo "install-tools: installing python3" >&2
    apt_install python3
fi

# --- mdbook, pinned
cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
want="mdbook v${MDBOOK_VERSION}"
have="$( (command -v mdbook >/dev/null && mdbook --version) 2>/dev/null || true)"
if [ "$have" = "$want" ]; then
    echo "install-tools: $want already installed"
else
    command -v cargo >/dev/null || { echo "install-tools: cargo not found (install Rust with rustup)" >&2; exit 1; }
    echo "install-tools: installing $want (found: ${have:-none})" >&2
    cargo install mdbook --version "$MDBOOK_VERSION" --locked --force
    have="$("$cargo_bin/mdbook" --version)"
    [ "$have" = "$want" ] || { echo "install-tools: installed mdbook reports '$have'" >&2; exit 1; }
    if [ "$(command -v mdbook || true)" != "$cargo_bin/mdbook" ]; then
        echo "install-tools: note: put $cargo_bin first on PATH to use the pinned mdbook" >&2
    fi
fi

# --- chromium (optional)
if [ "$with_chromium" -eq 1 ]; then
    if command -v chromium >/dev/null || command -v chromium-browser >/dev/null; then
        echo "install-tools: chromium already installed"
    else
        echo "install-tools: installing chromium (Debian package)" >&2
        apt_install chromium
    fi
fi
