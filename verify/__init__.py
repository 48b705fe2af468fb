"""subdivision-verify: symbolic verification and proof replay for papers on subdivision schemes.

The public API is :mod:`verify.api`, re-exported here (loaded on first use, so that
``python -m verify --help`` does not pay for sympy and python-flint).
"""
__version__ = "0.1.0"

__all__ = ["load_paper", "audit", "analyze", "analyze_family", "Budget", "Verdict", "Method",
           "Result", "Paper", "PaperAudit", "StationaryAnalysis", "FamilyAnalysis", "Laurent",
           "InputError"]


def __getattr__(name: str):
    if name in __all__:
        from . import api
        return getattr(api, name)
    raise AttributeError(f"module 'verify' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
