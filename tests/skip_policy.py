"""What a Python test does when a tool or a board image it needs is missing (the same rule as
tests/skip_or_fail.sh): a skip (77) on a developer's machine, a failure (1) under CI=true or
DC_REQUIRE_ALL=1 (scripts/test.sh sets it), so that CI never runs a silently smaller suite."""
import os


def strict():
    return os.environ.get("CI") == "true" or os.environ.get("DC_REQUIRE_ALL") == "1"


def missing(reason):
    """Prints why and returns the exit status to use."""
    if strict():
        print("FAIL: %s (a missing tool or image is a failure under CI=true and scripts/test.sh)" % reason)
        return 1
    print("SKIP: %s" % reason)
    return 77
