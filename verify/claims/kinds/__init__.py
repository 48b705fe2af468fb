"""Claim kinds; importing this package registers them all."""
from . import comparison, holder, informal, lagrange, masks, nonstationary, reproduction, smoothness, support  # noqa: F401
