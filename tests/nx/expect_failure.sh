#!/bin/sh
# expect_failure.sh REGEX command args...: passes when the command exits non-zero AND its
# output (stdout and stderr) matches the extended regular expression REGEX (expect_lines.sh).
regex="$1"
shift
exec sh "$(dirname "$0")/expect_lines.sh" --fails "$regex" -- "$@"
