"""pyfuzzy: fuzzy reactive motion control of a two-link arm among moving obstacles."""
from . import _native
from ._native import *  # noqa: F401,F403
