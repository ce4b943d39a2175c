#!/usr/bin/env bash
# usage: generate_resume.sh MJNAV WORKDIR: an interrupted generate resumed with --resume gives
# the same bytes as an uninterrupted run.
set -euo pipefail
mjnav="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
"$mjnav" scenes generate --out "$work/full" --count 3 --seed 5 --catalog primitives >/dev/null 2>&1
"$mjnav" scenes generate --out "$work/part" --count 3 --seed 5 --catalog primitives >/dev/null 2>&1
rm -rf "$work/part/house_0001"                      # as if interrupted before scene 1 finished
mkdir -p "$work/part/house_0001.partial.tmp-99999"  # ... leaving its staging folder behind
out=$("$mjnav" scenes generate --out "$work/part" --count 3 --seed 5 --catalog primitives --resume 2>/dev/null)
grep -q "house_0000: already complete, skipped" <<<"$out"
grep -q "house_0001: " <<<"$out"
diff -r "$work/full" "$work/part"                  # same bytes, staging folder gone
echo "ok: resumed run matches the uninterrupted one"
