#!/usr/bin/env bash
# expect-exit.sh CODE COMMAND...: runs COMMAND, fails (printing its stderr) unless it exits
# with CODE. Used by make check-configs.
set -u
want=$1; shift
err=$("$@" 2>&1 >/dev/null); got=$?
if [ "$got" != "$want" ]; then
  echo "expect-exit: '$*' exited $got, expected $want: $err" >&2
  exit 1
fi
