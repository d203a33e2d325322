#!/usr/bin/env bash
# cstab-inspect's contract (DESIGN §7): values at a configuration, in_workspace, and exit 2
# with the file named for each class of bad input.
set -u
BIN="$1"; ROOT="$2"
TMP=$(mktemp -d); trap 'rm -rf "$TMP"' EXIT
fails=0; passes=0
check() { if eval "$2"; then passes=$((passes+1)); else echo "FAIL: $1"; fails=$((fails+1)); fi; }

for p in "$ROOT"/data/problems/*.yaml; do
  n=$(grep -o "task_space: \[[^]]*\]" "$p" | head -1 | tr -cd ',' | wc -c); n=$((n+1))
  theta=$(printf '0.3%.0s,' $(seq 1 $n)); theta=${theta%,}
  "$BIN" "$p" --theta "$theta" --json "$TMP/o.json" > "$TMP/out" 2>&1; rc=$?
  check "$(basename "$p") answers" '[ $rc -eq 0 ]'
  for key in '"x"' '"J"' '"M"' '"C"' '"in_workspace"'; do check "$(basename "$p") JSON has $key" "grep -q '$key' '$TMP/o.json'"; done
done

P="$ROOT/data/problems/planar2r.yaml"
"$BIN" "$P" --theta 0.3,1.2 > "$TMP/out"; check "planar2r outside the L" 'grep -q "in_workspace = false" "$TMP/out"'
"$BIN" "$P" --theta -0.2,1.9 > "$TMP/out"; check "planar2r inside the L" 'grep -q "in_workspace = true" "$TMP/out"'

"$BIN" "$P" --theta 0.1 > /dev/null 2> "$TMP/err"; rc=$?
check "wrong theta count exits 2" '[ $rc -eq 2 ] && grep -q "expected 2" "$TMP/err"'
"$BIN" "$P" --theta 0.1,abc > /dev/null 2> "$TMP/err"; rc=$?
check "non-number theta exits 2" '[ $rc -eq 2 ] && grep -q "not a number" "$TMP/err"'

sed 's|planar2r.urdf|missing.urdf|' "$P" > "$TMP/p1.yaml"; sed -i "s|\.\./robots|$ROOT/data/robots|" "$TMP/p1.yaml"
"$BIN" "$TMP/p1.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "missing URDF exits 2 naming it" '[ $rc -eq 2 ] && grep -q "missing.urdf" "$TMP/err"'

printf '<robot name="x">\n  <link name="a">\n</robot>\n' > "$TMP/bad.urdf"
sed "s|../robots/planar2r.urdf|$TMP/bad.urdf|" "$P" > "$TMP/p2.yaml"
"$BIN" "$TMP/p2.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "malformed URDF exits 2 with a line" '[ $rc -eq 2 ] && grep -q "bad.urdf:[0-9]" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|tip: tool|tip: hand|' "$P" > "$TMP/p3.yaml"
"$BIN" "$TMP/p3.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "unknown tip exits 2" '[ $rc -eq 2 ] && grep -q "hand" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|task_space: \[x, y\]|task_space: [x, y, z]|' "$P" > "$TMP/p4.yaml"
"$BIN" "$TMP/p4.yaml" --theta 0,0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "task_space size mismatch exits 2" '[ $rc -eq 2 ] && grep -q "task_space" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|polygon: .*|polygon: [[0.3, 0.1], [0.6, 0.4], [0.6, 0.1], [0.3, 0.4]]|' "$P" > "$TMP/p5.yaml"
"$BIN" "$TMP/p5.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "non-simple polygon exits 2 naming edges" '[ $rc -eq 2 ] && grep -q "edge 1" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|joint_limits: .*|joint_limits: [[1, -1], [0, 1]]|' "$P" > "$TMP/p6.yaml"
"$BIN" "$TMP/p6.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "interval lower > upper exits 2 with line" '[ $rc -eq 2 ] && grep -q "p6.yaml:[0-9]*:[0-9]*: .*lower > upper" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|polygon: .*|polygon: [[0.3, 0.1], [0.6, 0.4]]|' "$P" > "$TMP/p7.yaml"
"$BIN" "$TMP/p7.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "polygon with 2 vertices exits 2" '[ $rc -eq 2 ] && grep -q "at least 3 vertices" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|max_joint_speed|max_joint_sped|' "$P" > "$TMP/p8.yaml"
"$BIN" "$TMP/p8.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "unknown key exits 2 with line" '[ $rc -eq 2 ] && grep -q "p8.yaml:[0-9]*:[0-9]*: unknown key" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|polygon: .*|polygon: [[2.0, 2.0], [2.5, 2.0], [2.5, 2.5]]|' "$P" > "$TMP/p9.yaml"
"$BIN" "$TMP/p9.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "unreachable workspace exits 2" '[ $rc -eq 2 ] && grep -q "reaches" "$TMP/err"'

sed -e "s|../robots|$ROOT/data/robots|" -e 's|base: base_link|base: ground|' "$P" > "$TMP/p10.yaml"
"$BIN" "$TMP/p10.yaml" --theta 0,0 > /dev/null 2> "$TMP/err"; rc=$?
check "unknown base exits 2" '[ $rc -eq 2 ] && grep -q "ground" "$TMP/err"'

echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
