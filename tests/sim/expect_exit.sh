#!/usr/bin/env bash
# expect_exit.sh CODE TEXT -- COMMAND...: passes when COMMAND exits with CODE and its output
# (stdout and stderr) contains TEXT.
set -u
code=$1 text=$2
shift 3
output=$("$@" 2>&1)
status=$?
if [[ $status -ne $code ]]; then
  echo "expected exit $code, got $status: $output"
  exit 1
fi
if [[ "$output" != *"$text"* ]]; then
  echo "expected output to contain '$text', got: $output"
  exit 1
fi
echo "ok: exit $status, '$text'"
