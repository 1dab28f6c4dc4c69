#!/usr/bin/env bash
# Mutation score of the audit's printed forms, register and modules (issue 30), on fixed samples.
#
#   bash scripts/mutants.sh issue      # the 29 mutants of the consultancy's α′, β′ and left
#                                      # T_W′→W printed forms (the 16 missed of issue 30)
#   bash scripts/mutants.sh shard      # shard 2/30 (0-based) of the issue's three files (55 mutants)
#   bash scripts/mutants.sh register   # shard 3/4 of src/audit/register.rs (14 mutants)
#   bash scripts/mutants.sh span       # shard 254/450 of src/formulation/** and src/response/**
#                                      # (25 mutants: response/variant.rs, consultancy/checks.rs)
#   bash scripts/mutants.sh ci         # the CI sample: the 14 mutants of α′ and β′, in a copy
#   bash scripts/mutants.sh all        # all five, one after the other
#
# Results: target/mutants/<sample>/mutants.out/ (caught.txt, missed.txt, unviable.txt, timeout.txt).
# The figures and each missed mutant are on derivations/audit-method.md ("Mutation score").
#
# Each sample runs only the test files that own the mutated code (`--cargo-arg=--test=…`):
# a mutant caught by a subset of the suite is caught by the whole suite, so the score is a
# lower bound of the whole suite's. The whole suite would rebuild ~50 test binaries per
# mutant, about 10 min each on two cores; the owning files take 20 s – 3 min a mutant
# (3 min for `span` on two cores shared at a load of 8–12).
#
# CI (.ci/run) runs `ci` only; the others take 8–30 min on two cores and stay a script.
# Needs cargo-mutants (`cargo install cargo-mutants --locked --version 27.1.0`). `issue`,
# `shard`, `register` and `span` mutate this tree in place (`--in-place`, one job: the
# equivalent of `--jobs 1`, and they reuse ./target), so run them in a clean checkout or
# worktree, never one being edited. `--baseline=skip`: the owning tests must pass on the
# unmutated tree first (run them); the time-outs are then fixed. `ci` mutates a copy
# (target/mutants-ci-tree, built in target/mutants-ci-target) with a baseline run, and
# leaves this tree untouched even when interrupted. A caught mutant can make a property
# test write tests/<file>.proptest-regressions: delete it after a run (it records a mutant,
# not a bug).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! git diff --quiet -- src tests; then
  echo "mutants.sh: src/ or tests/ has uncommitted changes; run it on a clean tree" >&2
  exit 2
fi

mkdir -p target/mutants/issue target/mutants/shard target/mutants/register target/mutants/span
common=(--in-place --baseline=skip --timeout 300 --build-timeout 900 --no-shuffle)

issue() {
  cargo mutants "${common[@]}" -o target/mutants/issue \
    --file src/formulation/consultancy/mod.rs \
    --re '(alpha_prime_printed|beta_prime_printed|t_wp_w_printed)( ->|$)' \
    --cargo-arg=--test=consultancy
}

shard() {
  cargo mutants "${common[@]}" -o target/mutants/shard \
    --file src/formulation/zhu/mod.rs --file src/stability/pk.rs \
    --file src/formulation/consultancy/mod.rs --shard 2/30 \
    --cargo-arg=--test=consultancy --cargo-arg=--test=golden_register
}

span() {
  cargo mutants "${common[@]}" -o target/mutants/span \
    --file 'src/formulation/**' --file 'src/response/**' --shard 254/450 \
    --cargo-arg=--test=consultancy --cargo-arg=--test=golden_register \
    --cargo-arg=--test=response_frames
}

# The CI sample (.ci/run): every mutant of the consultancy's atan forms of α′ and β′
# (S2.3.2-6/7; 14 mutants, 12 viable), with tests/consultancy.rs, in a copy of the tree
# (target/mutants-ci-tree, its own target dir): the checkout is never mutated, even by a
# killed run. With the baseline (the copy is built from scratch), and it fails below 10 caught
# (a renamed function would empty the sample).
ci() {
  local tree=target/mutants-ci-tree
  rm -rf "$tree" target/mutants/ci
  mkdir -p "$tree" target/mutants/ci
  tar --exclude=./target --exclude=./.git -cf - . | tar -xf - -C "$tree"
  # seed the copy's target dir with the dependencies this checkout has already built at the
  # test profile (CI's `cargo test` step), so only the crate itself is rebuilt there; the
  # crate's own artifacts and test binaries are left out (they are rebuilt from the copy)
  local seed="$PWD/target/mutants-ci-target/debug"
  if [ -d target/debug/deps ] && [ ! -d "$seed" ]; then
    local excl=(--exclude='incremental' --exclude='deps/skewwind*' --exclude='deps/libskewwind*'
      --exclude='.fingerprint/skewwind*' --exclude='build/skewwind*')
    for t in tests/*.rs benches/*.rs examples/*.rs; do
      excl+=(--exclude="deps/$(basename "$t" .rs)-*" --exclude="deps/lib$(basename "$t" .rs)-*")
    done
    mkdir -p "$seed"
    tar -C target/debug "${excl[@]}" -cf - . | tar -xf - -C "$seed"
  fi
  # (called as `ci || status=$?`, where `set -e` does not apply: keep cargo-mutants' status)
  local rc=0
  CARGO_TARGET_DIR="$PWD/target/mutants-ci-target" cargo mutants --in-place -d "$tree" \
    --timeout 120 --build-timeout 1800 --no-shuffle -o target/mutants/ci \
    --file src/formulation/consultancy/mod.rs \
    --re '(alpha_prime_printed|beta_prime_printed)( ->|$)' \
    --cargo-arg=--test=consultancy || rc=$?
  if [ "$rc" -ne 0 ]; then
    return "$rc"
  fi
  local caught
  caught=$(wc -l < target/mutants/ci/mutants.out/caught.txt)
  if [ "$caught" -lt 10 ]; then
    echo "mutants.sh ci: only $caught mutants caught (expected 12): the sample has changed" >&2
    return 1
  fi
}

register() {
  cargo mutants "${common[@]}" -o target/mutants/register \
    --file src/audit/register.rs --shard 3/4 \
    --cargo-arg=--test=golden_register --cargo-arg=--test=audit_json \
    --cargo-arg=--test=book_pages
}

status=0
case "${1:-issue}" in
  issue) issue || status=$? ;;
  shard) shard || status=$? ;;
  register) register || status=$? ;;
  span) span || status=$? ;;
  ci) ci || status=$? ;;
  all)
    issue || status=$?
    shard || status=$?
    register || status=$?
    span || status=$?
    ci || status=$?
    ;;
  *)
    echo "usage: bash scripts/mutants.sh [issue|shard|register|span|ci|all]" >&2
    exit 2
    ;;
esac
# cargo-mutants exits 2 when a mutant is missed, 3 on a time-out
exit "$status"
