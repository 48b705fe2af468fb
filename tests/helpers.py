"""Shared test helpers: B-spline masks and a one-step reproduction check written from the
definition f^1_i = sum_j a_{i - m j} f^0_j (independent of the engine's Conti-Hormann code)."""
from fractions import Fraction
from pathlib import Path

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


# ----------------------------------------------------------------------------- scheme files
# Tests write small scheme files from these pieces instead of repeating the TOML headers.

def paper_toml(pid: str = "t", title: str = "test", source: str = "none.txt") -> str:
    """The [paper] table of a test file.

    >>> paper_toml().splitlines()[1]
    '[paper]'
    """
    return f'\n[paper]\nid = "{pid}"\ntitle = "{title}"\nsource = "{source}"\n'


def _toml_value(value) -> str:
    """A Python int / str / list as TOML: strings quoted (they are exact expressions)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return '"' + str(value).replace("\\", "\\\\").replace('"', '\\"') + '"'


def _rules_toml(key: str, rules) -> str:
    """[[schemes.KEY.rules]] tables from (residue, offsets, weights) triples."""
    return "".join(f"[[schemes.{key}.rules]]\nresidue = {r}\noffsets = {_toml_value(list(o))}\n"
                   f"weights = {_toml_value(list(w))}\n" for r, o, w in rules)


def _parameters_toml(key: str, parameters) -> str:
    return "".join(f"[schemes.{key}.parameters.{name}]\n"
                   + (f'domain = "{dom}"\n' if dom is not None else "")
                   for name, dom in (parameters or {}).items())


def scheme_toml(key: str, arity: int = 2, *, mask=None, lowest: int | None = None, symbol: str | None = None,
                rules=None, parameters: dict | None = None, extra: str = "") -> str:
    """A stationary [schemes.KEY] table, defined by exactly one of mask (a coefficient list: a
    string such as "[1, 2, 1]/4" or a list, with lowest), symbol (a Laurent polynomial in z) or
    rules ((residue, offsets, weights) triples); parameters maps a name to its domain (or None).

    >>> print(scheme_toml("hat", symbol="(1 + z)^2/(2*z)"), end="")
    <BLANKLINE>
    [schemes.hat]
    arity = 2
    symbol = "(1 + z)^2/(2*z)"
    """
    head = f"\n[schemes.{key}]\narity = {arity}\n"
    if mask is not None:
        head += f"mask = {{ lowest = {lowest}, coefficients = {_toml_value(mask)} }}\n"
    if symbol is not None:
        head += f"symbol = {_toml_value(symbol)}\n"
    head += extra
    return head + _parameters_toml(key, parameters) + _rules_toml(key, rules or ())


def level_scheme_toml(key: str, arity: int, rules, weights: dict | None = None, domain: str | None = "(0, pi)",
                      parameter: str = "alpha", level: str = "k", parameters: dict | None = None, *,
                      symbol: str | None = None, functions: dict | None = None) -> str:
    """A non-stationary (level-dependent) scheme: rules as for scheme_toml (or a symbol in z,
    the parameter and the level), named weights in the parameter and the level; one parameter
    with the given domain unless parameters says otherwise ({} for none); functions maps a name
    to the fields of its [schemes.KEY.functions.NAME] table (e.g. kind = "trig-bspline").

    >>> print(level_scheme_toml("s", 2, [], {"w": "1/4^k"}, symbol="(1 + z)^2/(2*z) + w"), end="")
    <BLANKLINE>
    [schemes.s]
    arity = 2
    level = "k"
    symbol = "(1 + z)^2/(2*z) + w"
    [schemes.s.parameters.alpha]
    domain = "(0, pi)"
    [schemes.s.weights]
    w = "1/4^k"
    """
    params = {parameter: domain} if parameters is None else parameters
    text = f'\n[schemes.{key}]\narity = {arity}\nlevel = "{level}"\n'
    if symbol is not None:
        text += f"symbol = {_toml_value(symbol)}\n"
    text += _parameters_toml(key, params)
    for name, fields in (functions or {}).items():
        text += f"[schemes.{key}.functions.{name}]\n" + "".join(f"{f} = {_toml_value(v)}\n" for f, v in fields.items())
    if weights:
        text += f"[schemes.{key}.weights]\n" + "".join(f"{n} = {_toml_value(v)}\n" for n, v in weights.items())
    return text + _rules_toml(key, rules)


def claims_toml(*claims) -> str:
    """Several [[claims]] tables, each given as the arguments of claim_toml, ids c0, c1, ...
    unless given (the extra field may add at, domain, ...)."""
    out = []
    for n, args in enumerate(claims):
        kind, stated, *rest = args
        scheme = rest[0] if rest else None
        extra = rest[1] if len(rest) > 1 else ""
        out.append(claim_toml(kind, stated, scheme, extra, cid=f"c{n}"))
    return "".join(out)


def write_toml(tmp_path, text: str, name: str = "t.toml"):
    """The path of a scheme file written from text (dedented)."""
    import textwrap
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def input_error(tmp_path, text: str, name: str = "t.toml"):
    """The InputError that loading or auditing the file written from text raises (fails if none)."""
    import pytest

    from verify.claims.engine import audit
    from verify.core.errors import InputError
    from verify.core.loader import load_paper
    path = write_toml(tmp_path, text, name)
    with pytest.raises(InputError) as err:
        audit(load_paper(path))
    return err.value


def cli_check(tmp_path, text: str, capsys, name: str = "t.toml"):
    """(exit status, stderr) of `check FILE --quiet` run in-process on the file written from text."""
    from verify.cli import main
    path = write_toml(tmp_path, text, name)
    capsys.readouterr()
    status = main(["check", str(path), "--quiet"])
    return status, capsys.readouterr().err


def assert_input_error(tmp_path, text: str, field: str, match: str | None = None, claim: str = "c0"):
    """Loading the file written from text fails with one InputError naming the file, the
    claim and the field (and whose message matches the regular expression match); a field
    ending in '*' is a prefix (for positions inside a value whose spelling may change)."""
    import re
    err = input_error(tmp_path, text)
    assert (Path(err.where.file).name, err.where.claim) == ("t.toml", claim), str(err)
    if field.endswith("*"):
        assert err.where.field.startswith(field[:-1]), str(err)
    else:
        assert err.where.field == field, str(err)
    scheme = f"scheme {err.where.scheme}: " if err.where.scheme else ""
    assert f"t.toml: claim {claim}: {scheme}field '{field.rstrip('*')}" in str(err)
    if match is not None:
        assert re.search(match, err.message), err.message
    return err



def bad_input_tests(kind: str, header: str, scheme: str | None, cases, cli, argnames: str = "stated, field, match"):
    """The two bad-input tests of a kind's test file, for the module to bind to the names
    test_bad_input_names_file_claim_and_field and test_bad_input_exits_2_from_the_cli:

    - each case (stated, field, match) is a claim of the kind about scheme, after header, that
      is an input error naming the file, the claim c0 and the field (assert_input_error); with
      argnames "stated, scheme, field, match" a case names its scheme, with "stated, scheme,
      extra, field, match" also an extra line of the claim (at = ..., domain = ...);
    - cli = (stated, fragment, ...): `check` on that claim exits 2 and its stderr holds every
      fragment."""
    import pytest

    def names(tmp_path, stated, field, match, scheme=scheme, extra=""):
        assert_input_error(tmp_path, header + claims_toml((kind, stated, scheme, extra)), field, match)

    if argnames == "stated, field, match":
        def test_names(tmp_path, stated, field, match):
            names(tmp_path, stated, field, match)
    elif argnames == "stated, scheme, field, match":
        def test_names(tmp_path, stated, scheme, field, match):
            names(tmp_path, stated, field, match, scheme)
    else:
        assert argnames == "stated, scheme, extra, field, match", argnames

        def test_names(tmp_path, stated, scheme, extra, field, match):
            names(tmp_path, stated, field, match, scheme, extra)

    def test_cli(tmp_path, capsys):
        status, err = cli_check(tmp_path, header + claims_toml((kind, cli[0], scheme)), capsys)
        assert status == 2, err
        for fragment in cli[1:]:
            assert fragment in err, err

    return pytest.mark.parametrize(argnames, cases)(test_names), test_cli

# ----------------------------------------------------------------------------- level-dependent schemes
# Shared by the tests of the level-* kinds (tests/claims/kinds/) and test_determinism.py, with
# their facts worked out by hand (h = alpha/m^k throughout).

# binary, rules p_2i = p_i, p_2i+1 = (1/2 + s) p_i + (1/2 - s) p_(i+1), s = sin(h)/4: the mask
# (a_(1 - 2t) = weight of p_(i+t)) is a_-1 = 1/2 - s, a_0 = 1, a_1 = 1/2 + s, so
#   a^k(z) = (1/2 - s)/z + 1 + (1/2 + s) z = (1 + z) ((1/2 - s)/z + 1/2 + s);
# both sub-mask sums are 1 (a_0; a_-1 + a_1); a^k - a = s (z - 1/z) -> 0 like h/4 per
# coefficient, ||S_{a^k} - S_a|| = 2|s| = sin(h)/2 ~ h/2; the limit a = (1 + z)^2/(2 z) is the
# linear B-spline (C^0, not C^1).  On (0, pi/2) 0 < s < 1/4: the end weights are nonzero, a_-1
# != a_1 (no symmetry), no pole.
ASYM = level_scheme_toml("asym", 2, [(0, [0], [1]), (1, [0, 1], ["1/2 + s", "1/2 - s"])],
                         {"s": "sin(alpha/2^k)/4"}, domain="(0, pi/2)")

# the same with s = sin(h)/2 on (0, pi]: a_-1 = (1 - sin h)/2 vanishes at h = pi/2, a point of
# the set (alpha = pi/2 at k = 0, or alpha = pi at k = 1)
HALF = level_scheme_toml("half", 2, [(0, [0], [1]), (1, [0, 1], ["1/2 + s", "1/2 - s"])],
                         {"s": "sin(alpha/2^k)/2"}, domain="(0, pi]")

# ternary exponential B-spline of order 2, c = cos(alpha/3^(k+1)) = cos(h/3): the mask
# a_-2..a_2 = [3, 6c, 3(4c^2 - 1), 6c, 3]/(1 + 2c)^2 (symmetric about 0); sub-mask sums
#   residue 0: 3(4c^2 - 1)/(1 + 2c)^2 = 3(2c - 1)/(2c + 1),  residues 1, 2: (6c + 3)/(1 + 2c)^2 = 3/(2c + 1),
# equal only where c = 1 (h = 0): 1 + z + z^2 divides a^k(z) at no alpha > 0.  At h = 0 the mask
# is [1, 2, 3, 2, 1]/3 = (1 + z + z^2)^2/(3 z^2), the ternary linear B-spline (C^0, not C^1).
# 1 + 2c >= 1 + 2 cos(pi/3) = 2 on [0, pi): no pole.
E3 = level_scheme_toml("e3", 3, [(0, [0], ["3*(4*c^2 - 1)/(1 + 2*c)^2"]),
                                 (1, [0, 1], ["6*c/(1 + 2*c)^2", "3/(1 + 2*c)^2"]),
                                 (2, [0, 1], ["3/(1 + 2*c)^2", "6*c/(1 + 2*c)^2"])],
                       {"c": "cos(alpha/3^(k+1))"}, domain="[0, pi)")

# the same with c = cos(alpha/3^k) = cos(h) on (0, pi): 1 + 2c = 0 at h = 2 pi/3 (k = 0)
POLE = level_scheme_toml("pole", 3, [(0, [0], ["3*(4*c^2 - 1)/(1 + 2*c)^2"]),
                                     (1, [0, 1], ["6*c/(1 + 2*c)^2", "3/(1 + 2*c)^2"]),
                                     (2, [0, 1], ["3/(1 + 2*c)^2", "6*c/(1 + 2*c)^2"])],
                         {"c": "cos(alpha/3^k)"}, domain="(0, pi)")

# a weight d = sqrt(1 - sin(h)^2) - cos(h) that is 0 on (0, pi/2) but is no rational function of
# sin/cos of multiples of h: whether it is finite (or zero) cannot be decided exactly
ROOT = level_scheme_toml("root", 2, [(0, [0, 1], [1, "d"]), (1, [0, 1], ["1/2", "1/2"])],
                         {"d": "sqrt(1 - sin(alpha/2^k)^2) - cos(alpha/2^k)"}, domain="(0, pi/2)")

# parameter checks of every level-* kind: none, or two
NOPARAM = level_scheme_toml("noparam", 2, [(0, [0], [1]), (1, [0, 1], ["1/2 + 1/4^k", "1/2 - 1/4^k"])],
                            parameters={})
TWOPARAM = level_scheme_toml("twoparam", 2, [(0, [0], [1]), (1, [0, 1], ["1/2 + s", "1/2 - s"])],
                             {"s": "beta*sin(alpha/2^k)/4"}, parameters={"alpha": "(0, 1)", "beta": "(0, 1)"})

LEVEL_HEADER = paper_toml() + ASYM + HALF + E3 + POLE + ROOT + NOPARAM + TWOPARAM
