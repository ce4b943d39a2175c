#!/usr/bin/env bash
# usage: expect_failure.sh PATTERN COMMAND...  passes when COMMAND exits non-zero and its
# stderr contains PATTERN (a fixed string) on one line.
pattern="$1"; shift
err=$("$@" 2>&1 >/dev/null)
code=$?
if [ "$code" -eq 0 ]; then echo "expected failure, got exit 0"; exit 1; fi
if ! grep -qF -- "$pattern" <<<"$err"; then
  echo "exit $code, but stderr lacks '$pattern':"; echo "$err"; exit 1
fi
echo "ok: exit $code: $(grep -F -- "$pattern" <<<"$err" | head -1)"
