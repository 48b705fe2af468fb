"""The scheme model: arity, an exact (possibly parametric) mask, parameters with domains.

A mask is a map index -> sympy expression in the scheme's parameters.  Instantiating
the parameters with exact rationals gives a :class:`~verify.core.laurent.Laurent`.
Weight functions that papers define weights through (Lagrange polynomials, named
polynomial expressions) are built here so that scheme files stay declarative.

>>> L = lagrange_function([-1, 0, 1, 2])
>>> L(sympy.Integer(-1), sympy.Rational(1, 6))
-55/1296
"""
from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Callable, Mapping

import sympy

from .errors import Where
from .laurent import Laurent, to_fmpq

__all__ = ["Domain", "Parameter", "Rule", "Scheme", "Claim", "Paper", "lagrange_function",
           "expression_function", "bspline_function", "bspline_piece", "trig_bspline_value",
           "trig_bspline_function"]


@dataclass(frozen=True)
class Domain:
    """An interval of a real parameter, bounds exact (rational or symbolic such as pi/3)."""
    lower: sympy.Expr
    upper: sympy.Expr
    lower_closed: bool
    upper_closed: bool

    def contains(self, value) -> bool:
        above = value >= self.lower if self.lower_closed else value > self.lower
        below = value <= self.upper if self.upper_closed else value < self.upper
        return bool(above) and bool(below)

    def __str__(self):
        return (("[" if self.lower_closed else "(") + f"{self.lower}, {self.upper}"
                + ("]" if self.upper_closed else ")"))


@dataclass(frozen=True)
class Parameter:
    name: str
    symbol: sympy.Symbol
    domain: Domain | None
    note: str = ""


@dataclass(frozen=True)
class Rule:
    """f^{k+1}_{m i + residue} = sum_r weights[r] f^k_{i + offsets[r]}."""
    residue: int
    offsets: tuple[int, ...]
    weights: tuple[sympy.Expr, ...]


@dataclass(frozen=True)
class Scheme:
    """One scheme of a paper, as loaded: a frozen record.

    ``mask``, ``parameters`` and ``weights`` are read-only mappings.  ``functions`` (the
    helper callables the file defines) and ``_cache`` take no part in equality, hashing or
    repr; ``_cache`` memoises values computed from the scheme (its symbol at given
    parameter values, the level analysis of the claim kinds).  That is sound because each
    such value is a pure function of the frozen fields; the memo only saves recomputing it.
    Hashing uses key, file, arity and the mask, so that equal schemes hash alike.
    """
    key: str
    name: str
    arity: int
    mask: Mapping[int, sympy.Expr]
    parameters: Mapping[str, Parameter]
    definition: str                     # 'rules' | 'mask' | 'symbol'
    file: str
    rules: tuple[Rule, ...] | None = None
    note: str = ""
    citation: str = ""
    level: sympy.Symbol | None = None          # non-stationary: the mask depends on level k
    weights: Mapping[str, sympy.Expr] = field(default_factory=dict)
    functions: Mapping[str, Callable] = field(default_factory=dict, repr=False, compare=False)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        for name in ("mask", "parameters", "weights", "functions"):
            object.__setattr__(self, name, MappingProxyType(dict(getattr(self, name))))

    def __hash__(self):
        return hash((self.key, self.file, self.arity, frozenset(self.mask.items())))

    def __copy__(self):
        return self              # immutable, like a tuple (and a mappingproxy cannot be copied)

    def __deepcopy__(self, memo):
        return self

    @property
    def is_stationary(self) -> bool:
        return self.level is None

    @property
    def is_parametric(self) -> bool:
        return bool(self.parameters)

    def substitutions(self, values: Mapping[str, sympy.Expr] | None) -> dict:
        values = dict(values or {})
        missing = [p for p in self.parameters if p not in values]
        if missing:
            raise KeyError(f"no value for parameter(s) {', '.join(missing)} of scheme {self.key}")
        return {self.parameters[k].symbol: v for k, v in values.items() if k in self.parameters}

    def laurent(self, values: Mapping[str, sympy.Expr] | None = None) -> Laurent:
        """The exact symbol at the given parameter values (memoised, see the class docstring)."""
        if self.level is not None:
            raise ValueError(f"scheme {self.key} is non-stationary (its mask depends on the level "
                             f"{self.level}): it has no single symbol; use the level-* claim kinds")
        key = tuple(sorted((k, str(v)) for k, v in (values or {}).items()))
        if key not in self._cache:
            subs = self.substitutions(values)
            terms = {}
            for i, expr in self.mask.items():
                value = expr.subs(subs) if subs else expr
                if not value.is_Rational:
                    value = sympy.simplify(value)
                if not value.is_Rational:
                    raise ValueError(f"mask coefficient a_{i} of scheme {self.key} is not rational "
                                     f"at {dict(values or {})}: {value}")
                terms[i] = to_fmpq(value)
            self._cache[key] = Laurent.from_dict(terms)
        return self._cache[key]


@dataclass(frozen=True)
class Claim:
    """A claim of a paper as encoded in its scheme file (the stated part only)."""
    id: str
    kind: str
    scheme: str | None
    location: str
    quote: str
    stated: Mapping
    at: Mapping[str, sympy.Expr]
    domain: Mapping[str, Domain]
    depends_on: tuple[str, ...]
    note: str
    file: str
    interpretation: str = ""       # a declared departure from the printed text (shown on the card)
    reading: str = ""              # the name of the reading ``stated`` encodes, when there are others
    readings: tuple["Reading", ...] = ()   # other readings of the same sentence, each judged

    def where(self, field: str | None = None) -> Where:
        return Where(self.file, claim=self.id, field=field)


@dataclass(frozen=True)
class Reading:
    """Another reading of a claim's sentence: its own kind/stated (and scheme, at, domain),
    judged beside the claim's own; the claim's verdict stays that of its own reading."""
    name: str
    claim: "Claim"


@dataclass(frozen=True)
class Paper:
    """A paper's scheme file, as loaded.  Not hashable: ``schemes`` and ``claims`` are
    containers (a list, since tools build variants with dataclasses.replace)."""
    id: str
    title: str
    authors: tuple[str, ...]
    year: int | None
    venue: str
    source: str
    file: str
    schemes: dict[str, Scheme]
    claims: list[Claim]
    note: str = ""


def lagrange_function(nodes) -> Callable:
    """L(k, x) = prod_{j != k} (x - j)/(k - j), the fundamental Lagrange polynomial of node k."""
    nodes = [sympy.Integer(n) if isinstance(n, int) else n for n in nodes]

    def L(k, x):
        if k not in nodes:
            raise ValueError(f"{k} is not one of the nodes {nodes}")
        value = sympy.Integer(1)
        for j in nodes:
            if j != k:
                value *= (x - j) / (k - j)
        return sympy.expand(value)

    return L


def bspline_piece(degree: int, j: int, w):
    """The j-th uniform B-spline basis polynomial of the given degree on [0, 1].

    From the truncated-power form of the cardinal B-spline
    N(x) = (1/d!) sum_k (-1)^k binom(d+1, k) (x - k)_+^d evaluated at x = w + d - j,
    so j = 0 gives (1 - w)^d/d! and j = d gives w^d/d!.

    >>> w = sympy.Symbol("w")
    >>> sympy.factor(bspline_piece(3, 0, w))
    -(w - 1)**3/6
    """
    d = degree
    if not 0 <= j <= d:
        raise ValueError(f"basis index must be in 0..{d}, got {j}")
    x = w + d - j
    total = sum((-1) ** k * sympy.binomial(d + 1, k) * (x - k) ** d for k in range(d - j + 1))
    return sympy.expand(total / sympy.factorial(d))


def bspline_function(degree: int) -> Callable:
    """B(j, w): the uniform B-spline basis polynomial j of the given degree at w."""

    def B(j, w):
        if not (j.is_Integer if hasattr(j, "is_Integer") else isinstance(j, int)):
            raise ValueError(f"the basis index must be an integer, got {j}")
        return bspline_piece(degree, int(j), w)

    return B


def expression_function(name: str, arguments: list[sympy.Symbol], body: sympy.Expr) -> Callable:
    """A function given by an expression in its arguments (substitution, never evaluation)."""

    def f(*args):
        if len(args) != len(arguments):
            raise ValueError(f"{name} takes {len(arguments)} argument(s), got {len(args)}")
        return sympy.expand(body.subs(dict(zip(arguments, args)), simultaneous=True))

    return f



def trig_bspline_value(order: int, u: sympy.Rational, mesh: sympy.Expr) -> sympy.Expr:
    """T_0^order(u * mesh; mesh), the uniform trigonometric B-spline of Koch, Lyche, Neamtu
    and Schumaker, by its recurrence

        T_0^1(x) = [0 <= x < mesh],
        T_0^r(x) = (sin(x) T_0^(r-1)(x) + sin(r mesh - x) T_0^(r-1)(x - mesh)) / sin((r-1) mesh),

    at a point that is a rational multiple u of the mesh, which selects the polynomial piece
    exactly.  The result is a closed form in sin of multiples of the mesh.

    >>> h = sympy.Symbol("h", positive=True)
    >>> trig_bspline_value(4, sympy.Rational(1, 6), h)
    sin(h/6)**3/(sin(h)*sin(2*h)*sin(3*h))
    """
    if order < 1:
        raise ValueError(f"the order must be >= 1, got {order}")
    if order == 1:
        return sympy.Integer(1) if 0 <= u < 1 else sympy.Integer(0)
    left = trig_bspline_value(order - 1, u, mesh)
    right = trig_bspline_value(order - 1, u - 1, mesh)
    value = (sympy.sin(u * mesh) * left + sympy.sin((order - u) * mesh) * right) / sympy.sin(
        (order - 1) * mesh)
    return sympy.factor_terms(value)


def trig_bspline_function(order: int) -> Callable:
    """T(x, mesh): the trigonometric B-spline of the given order; x/mesh must be rational."""

    def T(x, mesh):
        if mesh.is_zero:
            raise ValueError("the mesh size must not be zero")
        u = sympy.powsimp(sympy.expand_power_exp(sympy.expand(x / mesh)), force=True)
        if not u.is_Rational:
            u = sympy.simplify(u)          # exact rewriting only: a rounded u would move the point
        if not u.is_Rational:
            raise ValueError(f"the point {x} is not a rational multiple of the mesh {mesh}")
        return trig_bspline_value(order, u, mesh)

    return T
