#!/usr/bin/env bash
# tests/mutate.sh — mutation testing: plant one plausible one-line bug at a time in a scratch
# copy of the sources, build, run the tests, and report whether a test caught it.
#
#   tests/mutate.sh                 # every mutant, each against the tests expected to catch it
#   tests/mutate.sh --full          # every mutant against the whole suite (minutes per mutant)
#   tests/mutate.sh --only bic-ln-n,fit-inflation   # some mutants
#   tests/mutate.sh --list          # the mutants, as a markdown table; nothing is built
#   tests/mutate.sh --dir DIR       # scratch folder (default: .mutate/ in the tree, git-ignored)
#   tests/mutate.sh -j N            # build and test jobs (default: nproc)
#
# The working tree is never changed. The scratch copy (DIR/tree: the tracked and the untracked,
# not ignored, files of the working tree) is configured in DIR/tree/build with ccache and
# VBI_SOURCE_DIR pointing at the working tree, so its compile commands are the working tree's
# own (ccache's base_dir makes the paths relative) and every file not mutated comes from the
# cache. The script builds once and runs the chosen tests unmutated (they must pass); then for
# each mutant: replace the exact original text (it must occur exactly once in the file, or the
# script stops: the table is out of date), build incrementally, run the tests, record caught /
# survived, restore the file. A mutant that does not compile counts as "caught (compiler)" and
# is flagged: choose mutants that compile. Exit status: 0 if every mutant was caught.
#
# Not part of .ci/run (a mutant costs an incremental build and a test run); run it before
# closing an issue that adds physics or criteria and record the table in docs/testing.md.
#
# The mutants, one a line: id | file | original text | replacement | build targets | test regex
# (the tests expected to catch it; ctest -R). Texts are exact, without " | " inside.
MUTANTS=$(cat <<'EOF'
impact-loaded-length-ft | src/vbi/studies/impact/impact.cpp | return span(s) / unit::kFoot; | return span(s); | unit_studies_impact_test | ^unit/studies/Impact
impact-interior-support | src/vbi/studies/impact/impact.cpp | return 0.5 * (span(k - 1) + span(k)) / unit::kFoot; | return span(k) / unit::kFoot; | unit_studies_impact_test | ^unit/studies/Impact
impact-shear-far-reaction | src/vbi/studies/impact/impact.cpp | return std::max(x - supports[static_cast<std::size_t>(s)], | return std::min(x - supports[static_cast<std::size_t>(s)], | unit_studies_impact_test | ^unit/studies/Impact
impact-aashto-cap | src/vbi/studies/impact/impact.cpp | std::min(0.30, 50.0 / (loaded_length_ft + 125.0)) | std::min(0.33, 50.0 / (loaded_length_ft + 125.0)) | unit_studies_impact_test | ^unit/studies/Impact
impact-csa-axles | src/vbi/studies/impact/impact.cpp | axles >= 3 ? 0.25 | axles > 3 ? 0.25 | unit_studies_impact_test | ^unit/studies/Impact
impact-en-dphi-fat | src/vbi/studies/impact/impact.cpp | (dphi_fat = 1.3)", 1.30 - 1.0} | (dphi_fat = 1.3)", 1.30} | unit_studies_impact_test | ^unit/studies/Impact
impact-lrfd-fatigue | src/vbi/studies/impact/impact.cpp | "AASHTO LRFD Table 3.6.2.1-1 fatigue and fracture", 0.15} | "AASHTO LRFD Table 3.6.2.1-1 fatigue and fracture", 0.33} | unit_studies_impact_test | ^unit/studies/Impact
fit-inflation | src/vbi/diagnose/fit.cpp | lu.inverse() * s2 * std::max(1.0, inflation) | lu.inverse() * s2 | unit_diagnose_criterion_test | ^unit/diagnose/(StandardUncertainty|FitBounded)
diagnose-inflation-call | src/vbi/diagnose/diagnose.cpp | StandardUncertainty(co.fit.jacobian, co.fit.residual, kept / std::max(1.0, co.n_eff)) | StandardUncertainty(co.fit.jacobian, co.fit.residual, 1.0) | unit_diagnose_diagnose_test | ^unit/diagnose/Diagnose\.ShippedDemonstration
fit-residual-dof | src/vbi/diagnose/fit.cpp | 2 * HalfSumSq(r) / (n - np) | 2 * HalfSumSq(r) / n | unit_diagnose_criterion_test | ^unit/diagnose/(StandardUncertainty|FitBounded)
bic-ln-n | src/vbi/diagnose/criterion.cpp | parameters * std::log(std::max(n_eff, 2.0)) | parameters * std::log(std::max(n, 2.0)) | unit_diagnose_criterion_test | ^unit/diagnose/(Bic|NameEffect)
tau-half | src/vbi/diagnose/criterion.cpp | tau += 2 * rho; | tau += rho; | unit_diagnose_criterion_test | ^unit/diagnose/(CorrelationLength|StandardUncertainty)
naming-relative-floor | src/vbi/diagnose/criterion.cpp | d.improvement < o.floor_relative * base) | d.improvement < o.floor_relative) | unit_diagnose_criterion_test | ^unit/diagnose/NameEffect
naming-delta-bic | src/vbi/diagnose/criterion.cpp | if (dbic < o.min_delta_bic) { | if (dbic < 0.5 * o.min_delta_bic) { | unit_diagnose_criterion_test | ^unit/diagnose/NameEffect
coulomb-slip-force | src/vbi/vehicle/law_coulomb.cpp | return {LawStepRow::Type::kFixed, m.mode * Fc_}; | return {LawStepRow::Type::kFixed, 0.5 * m.mode * Fc_}; | verification_link_laws_test | ^verification/CoulombFriction
coulomb-stick-limit | src/vbi/vehicle/law_coulomb.cpp | std::abs(F) > Fc_ * (1 + kForceRelTol) | std::abs(F) > 2 * Fc_ * (1 + kForceRelTol) | verification_link_laws_test | ^verification/CoulombFriction
nrmse-over-std | src/vbi/compare/metrics.cpp | c.rms_residual / c.rms_measured : NAN; | c.rms_residual / std::sqrt(var_m) : NAN; | unit_compare_alignment_test | ^unit/compare/Metrics
nrmse-overall | src/vbi/compare/metrics.cpp | out.nrmse = n ? std::sqrt(sum / n) : NAN; | out.nrmse = n ? std::sqrt(sum) / n : NAN; | unit_compare_alignment_test | ^unit/compare/Metrics
iso-class-bound | src/vbi/road/iso8608.cpp | : mean * 2.0}; | : mean * 4.0}; | verification_iso8608_test | ^verification/Iso8608
iso-n0 | src/vbi/road/iso8608.cpp | return gd_n0 * std::pow(n / kIsoN0, -waviness); | return gd_n0 * std::pow(n, -waviness); | verification_iso8608_test | ^verification/Iso8608
iri-base | src/vbi/road/iri.cpp | std::max(1.0, std::round(kIriBaseLength / dx)) | std::max(1.0, std::round(kIriBaseLength / dx) + 1.0) | verification_iri_test | ^verification/Iri
fe-consistent-mass | src/vbi/bridge/fe_girder.cpp | me *= el.m * h / 420.0; | me *= el.m * h / 402.0; | unit_bridge_fe_girder_test | ^unit/bridge/bridge_FeGirder
newmark-a3 | src/vbi/integrate/newmark_crossing.cpp | a3 = 1.0 / (2.0 * beta) - 1.0; | a3 = 1.0 / beta - 1.0; | verification_quarter_car_test verification_energy_test | ^verification/(quarter_car|energy)\.
newmark-a5 | src/vbi/integrate/newmark_crossing.cpp | a5 = dt / 2.0 * (gamma / beta - 2.0); | a5 = dt * (gamma / beta - 2.0); | verification_quarter_car_test verification_energy_test | ^verification/(quarter_car|energy)\.
girder-load-fraction | src/vbi/coupling/crossing.cpp | c_.load_fraction * contact::GirderForce( | contact::GirderForce( | verification_coupling_modes_test verification_section_forces_test regression_brushy_creek_regression_test | ^verification/(coupling_modes|SectionForces)\.|^regression/BrushyCreekRegression
EOF
)

set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DIR=$ROOT/.mutate
FULL=0
ONLY=""
LIST=0
JOBS=$(nproc)
while [[ $# -gt 0 ]]; do
  case $1 in
    --full) FULL=1 ;;
    --only) ONLY=$2; shift ;;
    --list) LIST=1 ;;
    --dir) DIR=$(realpath -m "$2"); shift ;;
    -j) JOBS=$2; shift ;;
    -h|--help) sed -n '2,/^# The mutants/p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tests/mutate.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
  shift
done

# Fields of the table, trimmed: ID FILE ORIG REPL TARGETS REGEX arrays.
ID=(); FILE=(); ORIG=(); REPL=(); TARGETS=(); REGEX=()
while IFS= read -r line; do
  [[ -z $line ]] && continue
  mapfile -t f < <(python3 -c 'import sys; [print(x.strip()) for x in sys.argv[1].split(" | ")]' "$line")
  if [[ ${#f[@]} -ne 6 ]]; then echo "tests/mutate.sh: malformed mutant line: $line" >&2; exit 2; fi
  if [[ -n $ONLY && ",$ONLY," != *",${f[0]},"* ]]; then continue; fi
  ID+=("${f[0]}"); FILE+=("${f[1]}"); ORIG+=("${f[2]}"); REPL+=("${f[3]}"); TARGETS+=("${f[4]}"); REGEX+=("${f[5]}")
done <<< "$MUTANTS"
N=${#ID[@]}
if [[ $N -eq 0 ]]; then echo "tests/mutate.sh: no mutant selected (--only $ONLY)" >&2; exit 2; fi

md_escape() { sed 's/|/\\|/g' <<< "$1"; }
if [[ $LIST -eq 1 ]]; then
  echo "| id | file | original | mutant | expected to catch it |"
  echo "|---|---|---|---|---|"
  for ((i = 0; i < N; ++i)); do
    echo "| ${ID[i]} | \`${FILE[i]}\` | \`$(md_escape "${ORIG[i]}")\` | \`$(md_escape "${REPL[i]}")\` | \`$(md_escape "${REGEX[i]}")\` |"
  done
  exit 0
fi

# Check every mutant against the working tree before building anything.
for ((i = 0; i < N; ++i)); do
  python3 - "$ROOT/${FILE[i]}" "${ORIG[i]}" "${ID[i]}" <<'PY' || exit 2
import sys
path, orig, mid = sys.argv[1:4]
n = open(path, encoding="utf-8").read().count(orig)
if n != 1:
    sys.exit(f"tests/mutate.sh: mutant {mid}: the original text occurs {n} times in {path} "
             f"(must be exactly once): update the table\n  {orig}")
PY
done

TREE=$DIR/tree
BUILD=$TREE/build
LOG=$DIR/logs
mkdir -p "$TREE" "$LOG"
t_start=$(date +%s)

# The scratch copy: only files whose content differs are written (a fresh mtime, so make
# rebuilds exactly those).
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard) | python3 -c '
import os, shutil, sys
root, tree = sys.argv[1], sys.argv[2]
copied = 0
for rel in sys.stdin.buffer.read().decode().split("\0"):
    if not rel or not os.path.isfile(os.path.join(root, rel)):
        continue
    src, dst = os.path.join(root, rel), os.path.join(tree, rel)
    if os.path.isfile(dst) and open(src, "rb").read() == open(dst, "rb").read():
        continue
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    shutil.copyfile(src, dst)
    shutil.copymode(src, dst)
    copied += 1
print(f"scratch copy {tree}: {copied} files written")
' "$ROOT" "$TREE"

restore() {  # restore(file): the working tree's version, with a fresh mtime
  cp "$ROOT/$1" "$TREE/$1"
}
CURRENT=""
trap '[[ -n $CURRENT ]] && restore "$CURRENT"' EXIT

cmake -S "$TREE" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
      -DVBI_SOURCE_DIR="$ROOT" > "$LOG/configure.txt" 2>&1 || { tail -30 "$LOG/configure.txt"; exit 1; }

build() {  # build(targets...): all targets with --full
  if [[ $FULL -eq 1 ]]; then
    cmake --build "$BUILD" -j"$JOBS"
  else
    cmake --build "$BUILD" -j"$JOBS" --target "$@"
  fi
}
run_tests() {  # run_tests(regex): the whole suite with --full
  if [[ $FULL -eq 1 ]]; then
    ctest --test-dir "$BUILD" -j"$JOBS" --timeout 1200
  else
    ctest --test-dir "$BUILD" -j"$JOBS" --timeout 1200 -R "$1"
  fi
}

# Build once, and the chosen tests must pass unmutated.
ALL_TARGETS=$(printf '%s\n' "${TARGETS[@]}" | tr ' ' '\n' | sort -u | tr '\n' ' ')
ALL_REGEX=$(printf '%s\n' "${REGEX[@]}" | sort -u | paste -sd'|')
echo "building the scratch copy ($([[ $FULL -eq 1 ]] && echo everything || echo "$ALL_TARGETS"))"
t0=$(date +%s)
# shellcheck disable=SC2086
build $ALL_TARGETS > "$LOG/build.txt" 2>&1 || { tail -40 "$LOG/build.txt"; exit 1; }
t_build=$(( $(date +%s) - t0 ))
t0=$(date +%s)
if ! run_tests "$ALL_REGEX" > "$LOG/baseline.txt" 2>&1; then
  tail -30 "$LOG/baseline.txt"
  echo "tests/mutate.sh: the tests fail without a mutant: fix them first" >&2
  exit 1
fi
t_base=$(( $(date +%s) - t0 ))
echo "built in ${t_build} s; unmutated tests passed in ${t_base} s ($(grep -o '[0-9]* tests failed out of [0-9]*' "$LOG/baseline.txt" | sed 's/.* out of //') tests)"

RESULT=(); FAILED=(); SECS=()
survived=0
for ((i = 0; i < N; ++i)); do
  t0=$(date +%s)
  CURRENT=${FILE[i]}
  python3 - "$TREE/${FILE[i]}" "${ORIG[i]}" "${REPL[i]}" <<'PY'
import sys
path, orig, repl = sys.argv[1:4]
text = open(path, encoding="utf-8").read()
assert text.count(orig) == 1, f"{path}: original text not found exactly once"
open(path, "w", encoding="utf-8").write(text.replace(orig, repl))
PY
  log=$LOG/${ID[i]}.txt
  # shellcheck disable=SC2086
  if ! build ${TARGETS[i]} > "$log" 2>&1; then
    RESULT+=("caught (compiler) ⚠"); FAILED+=("does not compile: choose a mutant that compiles")
  elif run_tests "${REGEX[i]}" >> "$log" 2>&1; then
    RESULT+=("**survived**"); FAILED+=("—"); survived=$((survived + 1))
  else
    RESULT+=("caught")
    FAILED+=("$(sed -n '/The following tests FAILED/,$p' "$log" | grep -oE '[0-9]+ - [^ ]+' | sed 's/^[0-9]* - //' | paste -sd' ' | sed 's/ /, /g')")
  fi
  restore "${FILE[i]}"
  CURRENT=""
  SECS+=($(( $(date +%s) - t0 )))
  printf '%-28s %-22s %4d s\n' "${ID[i]}" "${RESULT[i]}" "${SECS[i]}"
done
# Leave the scratch build unmutated (the restored files rebuilt), for the next run.
# shellcheck disable=SC2086
build $ALL_TARGETS > "$LOG/rebuild.txt" 2>&1 || true

echo
echo "Mutation run $(date '+%Y-%m-%d %H:%M'), $(git -C "$ROOT" rev-parse --short HEAD)$(git -C "$ROOT" diff --quiet HEAD -- src tests || echo ' + uncommitted changes'), mode: $([[ $FULL -eq 1 ]] && echo 'the whole suite per mutant' || echo 'the expected tests per mutant'), -j$JOBS; first build ${t_build} s, unmutated tests ${t_base} s, total $(( $(date +%s) - t_start )) s"
echo
echo "| id | file | mutant (original → replacement) | result | failing tests | time |"
echo "|---|---|---|---|---|---|"
for ((i = 0; i < N; ++i)); do
  echo "| ${ID[i]} | \`${FILE[i]}\` | \`$(md_escape "${ORIG[i]}")\` → \`$(md_escape "${REPL[i]}")\` | ${RESULT[i]} | $(md_escape "${FAILED[i]}") | ${SECS[i]} s |"
done
echo
echo "$((N - survived)) of $N caught, $survived survived; logs in $LOG"
[[ $survived -eq 0 ]]
