#!/usr/bin/env bash
# Mutation testing (mutmut) of the decision, network, referee and geometry core.
#
#   bash scripts/mutation.sh MODULE     one module (see the table below)
#   bash scripts/mutation.sh all        every module, one after the other
#   bash scripts/mutation.sh list       the module names
#   bash scripts/mutation.sh MODULE survivors
#                                       run again only the mutants that survived the last run
#                                       of MODULE (after adding tests) or that an interrupted
#                                       run never checked, keeping the other verdicts
#   bash scripts/mutation.sh MODULE only PATTERN...
#                                       a fresh run of only the mutants whose names match
#                                       the fnmatch patterns (e.g. the mutants of one new
#                                       function: 'playbook.export.positions_code.x__team_samples__*');
#                                       the score counts only those mutants
#
# Each module runs in its own scratch directory build/mutation/MODULE (mutmut reads its
# configuration from the working directory, so the scratch directory holds a setup.cfg that
# names the one file to mutate and the in-process tests that exercise it; the rest are
# symlinks to this checkout). Tests that run `playbook` in a subprocess would import the
# unmutated code, so only in-process tests are listed. Results land in
# build/mutation/MODULE/{score.txt,survivors.txt}; build/mutation/scores.txt collects the
# score lines. Mutants listed as equivalent in docs/testing.md are left out of the score.
# Not part of CI (too slow): expect minutes per module on one core.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)

# module | files to mutate | in-process tests (space separated) | tests left out: those that
# read the source text (mutmut rewrites it into its trampolines, so they fail on every mutant
# alike), run the export in a subprocess (which cannot see a mutant), or only repeat a check
# on the shipped playbooks that the fixture playbooks already make (for time; export_codegen
# also runs the rich playbook's short agreement run instead of its long one, the short one's
# reach checked by a test of its own) | optional
# mutmut process_isolation ("spawn": a fresh interpreter per mutant; empty: mutmut's fork).
# A mutant runs only against the tests that called its function while mutmut recorded which
# test calls what, so a factory called at import time (a registry's decider) counts for no
# test: tests of such objects build them inside the test (tests/coordination/test_deciders.py).
MODULES=$(cat <<'EOF'
roles|coordination/roles.py|tests/coordination/test_roles.py tests/coordination/test_deciders.py tests/coordination/test_roles_oracle.py
deciders|coordination/deciders.py|tests/coordination/test_deciders.py tests/coordination/test_deciders_oracle.py
chase_time|coordination/chase_time.py|tests/coordination/test_chase_time.py tests/coordination/test_chase_time_oracle.py
situational|coordination/situational.py|tests/coordination/test_situational.py tests/coordination/test_situational_oracle.py
assignment|coordination/assignment.py|tests/coordination/test_assignment.py tests/coordination/test_assignment_oracle.py tests/coordination/test_assignment_stay_oracle.py
send_policy|coordination/send_policy.py|tests/coordination/test_send_policy.py tests/coordination/test_send_policy_oracle.py
teammates|coordination/teammates.py|tests/coordination/test_teammates.py tests/coordination/test_teammates_oracle.py tests/coordination/brain/test_mates.py
team_ball|coordination/team_ball.py|tests/coordination/test_team_ball.py tests/coordination/test_team_ball_oracle.py
mates|coordination/brain/mates.py|tests/coordination/brain/test_mates.py
network|coordination/sim/network.py|tests/coordination/sim/test_network.py tests/coordination/sim/test_network_rates.py tests/coordination/sim/test_network_exact.py
referee|coordination/sim/referee.py|tests/coordination/sim/test_sim_referee.py tests/coordination/sim/test_referee_box.py tests/coordination/sim/test_referee_script.py
runtime|playbook/runtime.py|tests/playbook/test_runtime.py tests/playbook/test_runtime_oracle.py tests/playbook/test_runtime_selection.py tests/playbook/test_evaluate.py|tests/playbook/test_runtime.py::test_runtime_imports_only_math
positions|playbook/positions.py|tests/playbook/test_positions.py tests/playbook/test_positions_oracle.py
export_emit|playbook/export/literals.py playbook/export/conditions_code.py playbook/export/positions_code.py|tests/playbook/export/test_export_oracle.py tests/playbook/export/test_export_emitters.py tests/playbook/export/test_export_structure.py tests/playbook/export/test_export_injection.py tests/playbook/export/test_export_agreement.py tests/playbook/export/test_export_team_samples_emitter.py|tests/playbook/export/test_export_structure.py::test_export_is_byte_identical_across_processes tests/playbook/export/test_export_agreement.py::test_shipped_playbook_agrees
export_codegen|playbook/export/codegen.py|tests/playbook/export/test_export_structure.py tests/playbook/export/test_export_injection.py tests/playbook/export/test_export_emitters.py tests/playbook/export/test_export_oracle.py tests/playbook/export/test_export_agreement.py tests/playbook/export/test_export_codegen_agreement.py tests/playbook/export/test_export_codegen_layout.py tests/playbook/export/test_export_codegen_checks.py|tests/playbook/export/test_export_structure.py::test_export_is_byte_identical_across_processes tests/playbook/export/test_export_agreement.py::test_shipped_playbook_agrees tests/playbook/export/test_export_agreement.py::test_rich_playbook_agrees tests/playbook/export/test_export_codegen_agreement.py::test_short_run_reaches_every_strategy_and_formation
EOF
)

MUTMUT="$ROOT/.venv/bin/mutmut"
if [ ! -x "$MUTMUT" ]; then
  echo "scripts/mutation.sh: $MUTMUT is missing; run bash scripts/setup.sh (it installs the test extra)" >&2
  exit 1
fi

row() { printf '%s\n' "$MODULES" | awk -F'|' -v m="$1" '$1 == m'; }

run_module() {
  local name=$1 again=${2:-} line file tests skip isolation work existing rerun="" only=""
  if [ "$again" = only ]; then
    shift 2
    only="$*"
    again=""
  fi
  line=$(row "$name")
  if [ -z "$line" ]; then
    echo "scripts/mutation.sh: unknown module '$name'; expected one of: $(printf '%s\n' "$MODULES" | cut -d'|' -f1 | tr '\n' ' ')" >&2
    return 2
  fi
  file=$(printf '%s' "$line" | cut -d'|' -f2)
  tests=$(printf '%s' "$line" | cut -d'|' -f3)
  skip=$(printf '%s' "$line" | cut -d'|' -f4)
  isolation=$(printf '%s' "$line" | cut -d'|' -f5)
  existing=""
  for t in $tests; do
    # A listed test file may not exist yet on an older checkout; the rest still run.
    if [ -e "$t" ]; then existing="$existing $t"; fi
  done
  work="build/mutation/$name"
  if [ -n "$again" ]; then
    if [ ! -f "$work/results.txt" ]; then
      echo "scripts/mutation.sh: no earlier run of $name to take the survivors from" >&2
      return 2
    fi
    # After an `only` run the mutants outside its patterns were never meant to be checked.
    if [ -f "$work/only.txt" ]; then only=$(cat "$work/only.txt"); fi
    rerun=$(awk -F': ' -v only="$only" '{ sub(/^ +/, "", $1) } $2 == "survived" || $2 == "no tests" || $2 == "suspicious" || ($2 == "not checked" && only == "") { print $1 }' "$work/results.txt")
    if [ -z "$rerun" ]; then
      echo "scripts/mutation.sh: no survivors of $name to run again" >&2
      # shellcheck disable=SC2086
      (set -f && "$ROOT/.venv/bin/python" scripts/mutation_score.py "$name" "$work" docs/testing.md $only)
      return $?
    fi
    cp "$work/results.txt" "$work/results.before.txt"
  else
    rm -rf "$work"
    mkdir -p "$work"
    for entry in playbook coordination agent web strategies scenarios sweeps tests pyproject.toml; do
      if [ -e "$entry" ]; then ln -s "$ROOT/$entry" "$work/$entry"; fi
    done
  fi
  {
    echo "[mutmut]"
    echo "source_paths ="
    echo "    playbook"
    echo "    coordination"
    if [ -n "$isolation" ]; then echo "process_isolation = $isolation"; fi
    echo "only_mutate ="
    for f in $file; do echo "    $f"; done
    echo "also_copy ="
    for entry in agent web strategies scenarios sweeps; do
      if [ -e "$entry" ]; then echo "    $entry"; fi
    done
    echo "pytest_add_cli_args_test_selection ="
    for t in $existing; do echo "    $t"; done
    echo "pytest_add_cli_args ="
    echo "    -p"
    echo "    no:xdist"
    echo "    -p"
    echo "    no:cacheprovider"
    for t in $skip; do
      echo "    --deselect"
      echo "    $t"
    done
  } >"$work/setup.cfg"
  if [ -n "$only" ] && [ -z "$rerun" ]; then printf '%s\n' "$only" >"$work/only.txt"; fi
  echo "== mutation: $name ($file) with$existing${rerun:+ (again: $(echo $rerun | wc -w) survivors)}${only:+ (only: $only)}"
  # shellcheck disable=SC2086  # one mutant name per word
  # Patterns stay unexpanded by the shell (set -f): mutmut matches them against mutant names.
  # shellcheck disable=SC2086
  (set -f && cd "$work" && CI=true nice -n 19 "$MUTMUT" run --max-children 1 ${rerun:-$only} >run.log 2>&1) || {
    echo "scripts/mutation.sh: mutmut failed for $name; see $work/run.log" >&2
    tail -n 20 "$work/run.log" >&2
    return 1
  }
  (cd "$work" && "$MUTMUT" results --all true) >"$work/results.txt"
  # shellcheck disable=SC2086
  (set -f && "$ROOT/.venv/bin/python" scripts/mutation_score.py "$name" "$work" docs/testing.md $only)
}

case "${1:-}" in
  "" | -h | --help)
    sed -n 2,15p "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
  list) printf '%s\n' "$MODULES" | cut -d'|' -f1 ;;
  all)
    mkdir -p build/mutation
    : >build/mutation/scores.txt
    status=0
    for name in $(printf '%s\n' "$MODULES" | cut -d'|' -f1); do
      run_module "$name" || status=1
    done
    cat build/mutation/scores.txt
    exit $status
    ;;
  *)
    mkdir -p build/mutation
    case "${2:-}" in
      "") run_module "$1" ;;
      survivors) run_module "$1" again ;;
      only)
        if [ $# -lt 3 ]; then
          echo "scripts/mutation.sh: expected at least one mutant name pattern after 'only'" >&2
          exit 2
        fi
        run_module "$@"
        ;;
      *)
        echo "scripts/mutation.sh: expected 'survivors', 'only PATTERN...' or nothing after the module, got '$2'" >&2
        exit 2
        ;;
    esac
    ;;
esac
