#!/usr/bin/env bash
# The command-line contract of cstab-synth (DESIGN §7): exit 0 on a completed analysis,
# 2 on bad input with FILE:LINE in the message, --help with defaults, the JSON keys of §6.
set -u
BIN="$1"; ROOT="$2"
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }

"$BIN" --help > "$TMP/help" 2>&1; rc=$?
check "--help exits 0" '[ $rc -eq 0 ]'
check "--help shows the ahat gap default" 'grep -q "1e-09" "$TMP/help"'

"$BIN" "$ROOT/data/paper/section7.yaml" --json "$TMP/r.json" > "$TMP/out" 2> "$TMP/err"; rc=$?
check "section7 exits 0" '[ $rc -eq 0 ]'
for key in '"lti"' '"alpha_S"' '"alpha_T"' '"alpha_K"' '"alpha_K_full"' '"alpha_H"' '"mode"' '"criteria"' '"43"' \
           '"lhs_lower"' '"lhs_upper"' '"margin"' '"verdict"' '"H0_max"' '"binding"'; do
  check "JSON has $key" "grep -q '$key' '$TMP/r.json'"
done
check "JSON prints no inf or nan" '! grep -Eiq "\binf|nan\b" "$TMP/r.json"'
check "table names the binding criterion" 'grep -q "binding: (43)" "$TMP/out"'
check "experiment 1 is not certified by (43)" 'grep -q "(43).*not_certified" "$TMP/out"'

printf 'controller: {Kp: [100, 100], Kv: [10, 10]}\nenvironment:\n  stifness: rigid\n' > "$TMP/typo.yaml"
"$BIN" "$TMP/typo.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "typo exits 2" '[ $rc -eq 2 ]'
check "typo message has file:line" 'grep -q "typo.yaml:3:" "$TMP/err"'
check "typo message says what is expected" 'grep -q "expected" "$TMP/err"'

printf 'controller: {Kp: [100, 100], Kv: [10, 10]}\nenvironment: {stiffness: rigid}\ncompliance: {omega: 20}\n' > "$TMP/nob.yaml"
"$BIN" "$TMP/nob.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "missing alpha_JI exits 2" '[ $rc -eq 2 ]'
check "missing quantity is named" 'grep -q "alpha_JI" "$TMP/err"'

"$BIN" "$TMP/does-not-exist.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "missing file exits 2" '[ $rc -eq 2 ]'
"$BIN" > /dev/null 2>&1; rc=$?
check "no arguments exits 2" '[ $rc -eq 2 ]'

printf '{"quantities": {"alpha_M": {"lower": 2.5, "upper": 2.9, "status": "certified"}, "alpha_JI": {"lower": 13.0, "upper": 14.0, "status": "certified"}}}' > "$TMP/b.json"
"$BIN" "$ROOT/data/paper/section7.yaml" --bounds "$TMP/b.json" > "$TMP/out" 2> "$TMP/err"; rc=$?
check "--bounds report exits 0" '[ $rc -eq 0 ]'
check "--bounds report overrides" 'grep -q "2.9" "$TMP/out"'

echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
