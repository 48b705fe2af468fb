"""Shared test helpers: B-spline masks and a one-step reproduction check written from the
definition f^1_i = sum_j a_{i - m j} f^0_j (independent of the engine's Conti-Hormann code)."""
from fractions import Fraction

from verify.core.laurent import Laurent


def bspline(m: int, degree: int) -> Laurent:
    """Uniform m-ary B-spline of the given degree: m ((1 + ... + z^(m-1))/m)^(degree+1)."""
    base = Laurent.from_coeffs([1] * m, 0) / m
    return (base ** (degree + 1)) * m


def reproduces_one_step(a: Laurent, m: int, degree: int, tau) -> bool:
    """S maps p(j) to p((i - tau)/m) for p = x^d, d <= degree (enough by affine invariance)."""
    tau = Fraction(str(tau))
    terms = {i: Fraction(str(c)) for i, c in a.terms().items()}
    for d in range(degree + 1):
        for i in range(-3 * m, 3 * m):
            value = sum(c * Fraction(((i - idx) // m)) ** d for idx, c in terms.items()
                        if (i - idx) % m == 0)
            if value != ((i - tau) / m) ** d:
                return False
    return True


def claim_toml(kind: str, stated: str, scheme: str | None = None, extra: str = "", cid: str = "c") -> str:
    """One [[claims]] table of a scheme file (stated is written inline, as TOML)."""
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "{kind}"\n'
            + (f'scheme = "{scheme}"\n' if scheme else "")
            + f'location = "here"\nquote = "q"\nstated = {stated}\n{extra}\n')


def audit_toml(tmp_path, text: str):
    """The results of auditing a scheme file written from text (header, schemes and claims)."""
    import textwrap

    from verify.claims.engine import audit
    from verify.core.loader import load_paper
    path = tmp_path / "t.toml"
    path.write_text(textwrap.dedent(text))
    return [outcome.result for outcome in audit(load_paper(path)).outcomes]
