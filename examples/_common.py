"""What the examples share: the --quick flag (the test suite's smaller runs) and a table."""
import sys


def quick():
    """True when run as a test (``--quick``): smaller runs, the same checks."""
    return "--quick" in sys.argv[1:]


def table(rows, header):
    """Print rows of numbers under a header, aligned."""
    print("  ".join(f"{h:>12}" for h in header))
    for row in rows:
        print("  ".join(f"{v:>12.4g}" if isinstance(v, float) else f"{v:>12}" for v in row))
