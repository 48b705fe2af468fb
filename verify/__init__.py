"""subdivision-verify: symbolic verification and proof replay for papers on subdivision schemes."""
__version__ = "0.1.0"
