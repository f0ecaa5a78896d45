#!/bin/sh
# The 100-finch-skull measurement of docs/prepare.md: runs `morphosphere-cli prepare` on every
# skull, one at a time (2 shared cores), and summarizes the JSON reports.
# usage: tests/prepare/measure_finch_skulls.sh BUILD_DIR [OUT_DIR]
set -eu
build=${1:?usage: measure_finch_skulls.sh BUILD_DIR [OUT_DIR]}
out=${2:-$build/finch-skulls-prepared}
data=$(dirname "$0")/../../../shared/data/finch-skulls
[ -d "$data" ] || { echo "missing $data (shared real data)" >&2; exit 2; }
mkdir -p "$out"
start=$(date +%s)
for skull in "$data"/*.stl; do
  name=$(basename "$skull" .stl)
  "$build/bin/morphosphere-cli" prepare "$skull" --out "$out/$name.ply" --report "$out/$name.json" --quiet \
    > "$out/$name.txt" 2>&1 || true
done
end=$(date +%s)
python3 - "$out" "$((end - start))" <<'PY'
import json, pathlib, sys
out, seconds = pathlib.Path(sys.argv[1]), int(sys.argv[2])
valid, refused, means, maxima, methods = 0, [], [], [], {}
for report in sorted(out.glob("*.json")):
    r = json.loads(report.read_text())
    if not r.get("valid"):
        refused.append((report.stem, r.get("reason", "?")))
        continue
    p = r["preparation"]
    mean = p["deviation"]["meanRelative"] if p["changed"] else 0.0
    if mean < 0.005:
        valid += 1
    means.append(mean)
    maxima.append(p["deviation"]["maxRelative"] if p["changed"] else 0.0)
    accepted = [a["method"] for a in p["repairAttempts"] if a["accepted"]]
    key = accepted[0] if accepted else "unchanged"
    methods[key] = methods.get(key, 0) + 1
print(f"{valid} of {valid + len(refused)} valid genus 0 with mean deviation < 0.5 % of the diagonal ({seconds} s)")
if means:
    print(f"mean deviation: largest {100 * max(means):.4f} %, average {100 * sum(means) / len(means):.4f} %;"
          f" max deviation: largest {100 * max(maxima):.3f} %")
for method, count in sorted(methods.items()):
    print(f"  {count:3d}  {method}")
for name, reason in refused:
    print(f"refused {name}: {reason}")
PY
