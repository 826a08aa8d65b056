#!/bin/sh
# ends_after_term.sh AFTER WITHIN command args...: starts the command (a job that hangs), sends it
# SIGTERM after AFTER seconds and passes when it has ended within WITHIN seconds more, whatever its
# status; otherwise kills it (SIGKILL) and fails.
after="$1"
within="$2"
shift 2
"$@" &
pid=$!
sleep "$after"
if ! kill -0 "$pid" 2>/dev/null; then
  echo "ends_after_term: the command ended before SIGTERM (it should hang until then)" >&2
  exit 1
fi
kill -TERM "$pid"
t=0
while kill -0 "$pid" 2>/dev/null; do
  if [ "$t" -ge "$within" ]; then
    kill -KILL "$pid" 2>/dev/null
    echo "ends_after_term: still running ${within} s after SIGTERM" >&2
    exit 1
  fi
  sleep 1
  t=$((t + 1))
done
wait "$pid"
echo "ends_after_term: ended within ${t} s of SIGTERM (status $?)"
exit 0
