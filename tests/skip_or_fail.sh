#!/bin/sh
# skip_or_fail.sh REASON: what a test does when a tool or a board image it needs is missing.
# A skip (exit 77, CTest's SKIP_RETURN_CODE) on a developer's machine, where a smaller suite is
# a choice; a failure (exit 1) under CI=true or DC_REQUIRE_ALL=1 (scripts/test.sh sets it), where
# a missing tool would otherwise make the suite silently smaller.
if [ "${CI:-}" = true ] || [ "${DC_REQUIRE_ALL:-}" = 1 ]; then
  echo "FAIL: $1 (a missing tool or image is a failure under CI=true and scripts/test.sh)"
  exit 1
fi
echo "SKIP: $1"
exit 77
