"""dbugsim: a 2D simulator of robots among moving obstacles and people, the reference
implementation of the D-Bug0 planner. Runs here are the CLI's runs: the same scenario, planner
and seed give the same states bit for bit.

The functions and classes are the extension dbugsim._core's (docs/python.md); dbugsim.gym holds
the Gymnasium environments, NavEnv and VectorNavEnv.
"""

from dbugsim._core import *  # noqa: F401,F403 (the package is the extension's names)
from dbugsim._core import __version__  # noqa: F401
