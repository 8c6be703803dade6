"""Runs pytest on the given test files with this interpreter (the one CMake built the module for).

Exits 77, which ctest reports as skipped, with a clear message when pytest or numpy is missing.
"""
import sys

for needed, package in (("pytest", "python3-pytest"), ("numpy", "python3-numpy")):
    try:
        __import__(needed)
    except ImportError:
        print(f"SKIPPED: {needed} is not installed for {sys.executable} "
              f"(Debian: apt-get install {package}; or configure with -DPython_EXECUTABLE=<an interpreter with it>)")
        sys.exit(77)

import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
