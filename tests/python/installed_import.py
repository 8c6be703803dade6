"""Exits 0 when `legik` imports from the directory given (an installation), else 1."""
import os
import sys

import legik

where = os.path.realpath(os.path.dirname(legik.__file__))
expected = os.path.realpath(os.path.join(sys.argv[1], "legik"))
print(where)
sys.exit(0 if where == expected else 1)
