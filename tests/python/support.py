"""Shared helpers of the Python tests run as scripts by ctest (test_dask.py, test_example.py)."""
import os
import sys


def skip_or_fail(test, reason):
    """Missing prerequisites of ctest's `test`: a failure on CI, a skip (exit 77) elsewhere."""
    if os.environ.get("CI") == "true":
        sys.exit(test + ": " + reason)
    print(test + " skipped: " + reason)
    sys.exit(77)
