#!/bin/sh
# expect_lines.sh [--fails] REGEX... -- command args...: passes when the command exits 0 (with
# --fails: non-zero) AND its output (stdout and stderr) matches every extended regular expression
# given before the "--". expect_failure.sh is the --fails form with one expression.
fails=0
if [ "${1:-}" = "--fails" ]; then
  fails=1
  shift
fi
n=0
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  n=$((n + 1))
  eval "regex_$n=\$1"
  shift
done
if [ "$#" -eq 0 ]; then
  echo "expect_lines: no -- before the command" >&2
  exit 2
fi
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out" | tail -n 40
if [ "$fails" -eq 0 ] && [ "$rc" -ne 0 ]; then
  echo "expect_lines: the command exited with status $rc" >&2
  exit 1
fi
if [ "$fails" -eq 1 ] && [ "$rc" -eq 0 ]; then
  echo "expect_lines: the command succeeded; it should have failed" >&2
  exit 1
fi
i=1
while [ "$i" -le "$n" ]; do
  eval "regex=\$regex_$i"
  if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
    echo "expect_lines: exit status $rc, but no output matched: $regex" >&2
    exit 1
  fi
  i=$((i + 1))
done
echo "expect_lines: exit status $rc and all $n expected lines"
exit 0
