"""Claim kinds; importing this package registers them all.  No kind module imports another:
shared phrases are in :mod:`verify.claims.evidence`, decisions in the analysis facades."""
from . import (  # noqa: F401
    comparison,
    holder,
    informal,
    lagrange,
    level_relations,
    level_series,
    level_smoothness,
    level_support,
    level_symbols,
    masks,
    matrix,
    norms,
    optimality,
    reproduction,
    smoothness,
    support,
)
