#!/bin/sh
# expect_lines.sh REGEX... -- command args...: passes when the command exits 0 AND its output
# (stdout and stderr) matches every extended regular expression given before the "--".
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
if [ "$rc" -ne 0 ]; then
  echo "expect_lines: the command exited with status $rc" >&2
  exit 1
fi
i=1
while [ "$i" -le "$n" ]; do
  eval "regex=\$regex_$i"
  if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
    echo "expect_lines: no output matched: $regex" >&2
    exit 1
  fi
  i=$((i + 1))
done
echo "expect_lines: status 0 and all $n expected lines"
exit 0
