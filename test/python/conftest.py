# The package under test from the source tree (src/humanoid_skills), ahead of any installed copy.
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "src"))
