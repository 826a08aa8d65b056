#!/bin/sh
# expect_failure.sh REGEX command args...: passes when the command exits non-zero AND its
# output (stdout and stderr) matches the extended regular expression REGEX.
regex="$1"
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out" | tail -n 40
if [ "$rc" -eq 0 ]; then
  echo "expect_failure: the command succeeded; it should have failed" >&2
  exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then
  echo "expect_failure: exit status $rc, but no output matched: $regex" >&2
  exit 1
fi
echo "expect_failure: exit status $rc and the expected message"
exit 0
