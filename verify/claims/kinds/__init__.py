"""Claim kinds; importing this package registers them all."""
from . import comparison, informal, lagrange, masks, reproduction, smoothness, support  # noqa: F401
