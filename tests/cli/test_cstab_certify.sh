#!/usr/bin/env bash
# cstab-certify's contract (DESIGN §6-§7): the JSON report's keys, brackets that hold the
# grid's values, --bounds round trip into cstab-synth, cstab-synth from a URDF, and exit 2
# with the file named for bad input.
set -u
CERT="$1"; SYNTH="$2"; ROOT="$3"
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }

P="$ROOT/data/problems/minnesota2.yaml"
"$CERT" "$P" --json "$TMP/c.json" > "$TMP/out" 2> "$TMP/err"; rc=$?
check "minnesota2 certifies (exit 0)" '[ $rc -eq 0 ]'
for q in alpha_M alpha_JI alpha_J alpha_Kin beta_Kin alpha_M1 alpha_M2 alpha_dC; do
  check "report has $q" "python3 -c 'import json,sys; d=json.load(open(\"$TMP/c.json\"))[\"quantities\"][\"$q\"]; sys.exit(0 if d[\"status\"]==\"certified\" and d[\"lower\"]<=d[\"upper\"] and d[\"rel_gap\"]<=1e-6 and all(k in d for k in (\"witness\",\"cells\",\"seconds\")) and all(k in d[\"witness\"] for k in (\"theta\",\"x\",\"params\")) else 1)'"
done
check "table names alpha_M" 'grep -q "^alpha_M " "$TMP/out"'

# the paper's grid (heuristic) stays below the certified upper end
"$CERT" "$P" --grid 200 --json "$TMP/g.json" > "$TMP/gout" 2>/dev/null; rc=$?
check "grid runs (exit 0)" '[ $rc -eq 0 ] && grep -q heuristic "$TMP/gout"'
check "grid values <= certified upper" "python3 -c '
import json,sys
c=json.load(open(\"$TMP/c.json\"))[\"quantities\"]; g=json.load(open(\"$TMP/g.json\"))[\"quantities\"]
sys.exit(0 if all(g[k][\"lower\"] <= c[k][\"upper\"] and g[k][\"upper\"] is None for k in (\"alpha_M\",\"alpha_JI\",\"alpha_J\")) else 1)'"

# the report feeds cstab-synth; a problem without bounds: certifies on its own, with the same verdicts
sed -e "s|\.\./robots|$ROOT/data/robots|" "$P" > "$TMP/m.yaml"
"$SYNTH" "$TMP/m.yaml" --bounds "$TMP/c.json" --json "$TMP/s1.json" > /dev/null 2>&1; rc=$?
check "synth --bounds REPORT (exit 0)" '[ $rc -eq 0 ]'
"$SYNTH" "$TMP/m.yaml" --json "$TMP/s2.json" > "$TMP/s2.out" 2>/dev/null; rc=$?
check "synth certifies from the URDF (exit 0)" '[ $rc -eq 0 ] && grep -q "certified from the model" "$TMP/s2.out"'
# (two certifications: with several workers sharing a heap, each upper end is reproducible only
# to within its rel_tol, 1e-6 here, and H0_max with it)
check "both give the same H0_max" "python3 -c '
import json,sys
a=json.load(open(\"$TMP/s1.json\")); b=json.load(open(\"$TMP/s2.json\"))
sys.exit(0 if a[\"H0_max\"] is not None and abs(a[\"H0_max\"]-b[\"H0_max\"]) <= 1e-5*a[\"H0_max\"] else 1)'"

# a singular configuration inside W: unbounded, never a number
"$CERT" "$ROOT/tests/data/elbow3-singular.yaml" --json "$TMP/u.json" --time-limit 2 > "$TMP/uout" 2>/dev/null; rc=$?
check "singular W exits 0" '[ $rc -eq 0 ]'
check "alpha_JI unbounded, upper null" "python3 -c '
import json,sys
d=json.load(open(\"$TMP/u.json\"))[\"quantities\"][\"alpha_JI\"]
sys.exit(0 if d[\"status\"]==\"unbounded\" and d[\"upper\"] is None and len(d[\"witness\"][\"theta\"])==3 else 1)'"
check "no inf or nan printed" '! grep -qiE "\binf\b|nan" "$TMP/uout" "$TMP/u.json"'

# bad input
"$CERT" "$ROOT/data/paper/section7.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "no robot: exits 2 naming the file" '[ $rc -eq 2 ] && grep -q "section7.yaml" "$TMP/err" && grep -q "robot" "$TMP/err"'
"$CERT" "$P" --rel-tol 2 > /dev/null 2> "$TMP/err"; rc=$?
check "bad --rel-tol exits 2" '[ $rc -eq 2 ] && grep -q "rel-tol" "$TMP/err"'
"$CERT" "$TMP/nope.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "missing problem exits 2" '[ $rc -eq 2 ] && grep -q "nope.yaml" "$TMP/err"'
sed -e "s|\.\./robots|$ROOT/data/robots|" -e 's|rel_tol: 1.0e-6|rel_tol: 1.0e-6, tolerance: 3|' "$P" > "$TMP/typo.yaml"
"$CERT" "$TMP/typo.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "unknown certify key exits 2 with a line" '[ $rc -eq 2 ] && grep -q "typo.yaml:[0-9]" "$TMP/err"'
sed -e "s|\.\./robots|$ROOT/data/robots|" -e 's|\[-0.25, 0.60\], \[0.25, 0.60\]|[5.0, 5.0], [5.5, 5.0]|' -e 's|\[0.25, 0.9024\], \[-0.25, 0.9024\]|[5.5, 5.5], [5.0, 5.5]|' "$P" > "$TMP/far.yaml"
"$CERT" "$TMP/far.yaml" > /dev/null 2> "$TMP/err"; rc=$?
check "unreachable W exits 2" '[ $rc -eq 2 ] && grep -qi "reach" "$TMP/err"'
"$CERT" --help > "$TMP/help"; rc=$?
check "--help exits 0 with defaults" '[ $rc -eq 0 ] && grep -q -- "--threads" "$TMP/help"'

echo "cstab-certify CLI: $passes passed, $fails failed"
[ $fails -eq 0 ]
