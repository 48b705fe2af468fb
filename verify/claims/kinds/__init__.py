"""Claim kinds; importing this package registers them all."""
from . import (comparison, holder, informal, lagrange, masks, reproduction,  # noqa: F401
               nonstationary, smoothness, support)
