#!/usr/bin/env bash
# Mutation score of the audit's printed forms and register (issue 30), on fixed samples.
#
#   bash scripts/mutants.sh issue      # the 29 mutants of the consultancy's α′, β′ and left
#                                      # T_W′→W printed forms (the 16 missed of issue 30)
#   bash scripts/mutants.sh shard      # shard 2/30 (0-based) of the issue's three files (55 mutants)
#   bash scripts/mutants.sh register   # shard 3/4 of src/audit/register.rs (14 mutants)
#   bash scripts/mutants.sh all        # the three, one after the other
#
# Results: target/mutants/<sample>/mutants.out/ (caught.txt, missed.txt, unviable.txt, timeout.txt).
# The figures and each missed mutant are on derivations/audit-method.md ("Mutation score").
#
# Each sample runs only the test files that own the mutated code (`--cargo-arg=--test=…`):
# a mutant caught by a subset of the suite is caught by the whole suite, so the score is a
# lower bound of the whole suite's. The whole suite would rebuild ~50 test binaries per
# mutant, about 10 min each on two cores; the owning files take 30–60 s a mutant.
#
# Not run in CI: the smallest sample takes about 20 min on two cores. Needs cargo-mutants
# (`cargo install cargo-mutants --locked`; measured with 27.1.0). It mutates the tree in place
# (`--in-place`, one job: the equivalent of `--jobs 1`, and it reuses ./target), so run it in
# a clean checkout or worktree, never one being edited. `--baseline=skip`: the owning tests
# must pass on the unmutated tree first (run them); the time-outs are then fixed.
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
  CARGO_TARGET_DIR="$PWD/target/mutants-ci-target" cargo mutants --in-place -d "$tree" \
    --timeout 120 --build-timeout 1800 --no-shuffle -o target/mutants/ci \
    --file src/formulation/consultancy/mod.rs \
    --re '(alpha_prime_printed|beta_prime_printed)( ->|$)' \
    --cargo-arg=--test=consultancy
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
    ;;
  *)
    echo "usage: bash scripts/mutants.sh [issue|shard|register|span|ci|all]" >&2
    exit 2
    ;;
esac
# cargo-mutants exits 2 when a mutant is missed, 3 on a time-out
exit "$status"
