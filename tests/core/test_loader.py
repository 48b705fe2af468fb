"""Bad input to the scheme-file loader: every error is an InputError naming file, claim or
scheme, and field.

Each test writes a small TOML file to ``tmp_path``; the base file is a valid paper with
one binary scheme ``s`` (the linear B-spline, mask [1/2, 1, 1/2] from index -1) and one
``mask`` claim ``c1`` about it.  A test varies one piece of it.
"""
from __future__ import annotations

import pytest
import sympy
from helpers import claim_toml, level_scheme_toml

from verify.claims.engine import audit, prepare
from verify.core.errors import InputError
from verify.core.expr import PrintedDecimal
from verify.core.loader import load_paper, scheme_from_text

# ----------------------------------------------------------------------------- helpers
PAPER = '''\
[paper]
id = "tiny"
title = "A tiny paper"
source = "tiny.txt"
'''

HAT = '["1/2", 1, "1/2"]'          # the linear B-spline (hat function) mask, from index -1
HAT_STATED = '{ coefficients = ["1/2", 1, "1/2"], lowest = -1 }'
PARAMETER_A = '[schemes.s.parameters.a]\ndomain = "(0, 1)"\n'


def scheme(arity="2", coefficients=HAT, lowest="-1", key="s", extra=""):
    """A scheme given by [schemes.KEY.mask]; ``extra`` goes into [schemes.KEY] (e.g. parameters)."""
    return (f'\n[schemes.{key}]\narity = {arity}\n{extra}\n'
            f'[schemes.{key}.mask]\nlowest = {lowest}\ncoefficients = {coefficients}\n')


def rules_scheme(rules, arity="2", key="s"):
    """A scheme given by [[schemes.KEY.rules]]; ``rules`` is a list of (residue, offsets, weights)."""
    text = f'\n[schemes.{key}]\narity = {arity}\n'
    for residue, offsets, weights in rules:
        text += (f'\n[[schemes.{key}.rules]]\nresidue = {residue}\n'
                 f'offsets = {offsets}\nweights = {weights}\n')
    return text


def claim(cid="c1", kind="mask", stated=HAT_STATED, scheme_key="s", extra="",
          location='"Section 1"', quote='"the mask is [1/2, 1, 1/2]"'):
    """One [[claims]] table; pass None to leave a field out; ``extra`` adds lines."""
    lines = ["", "[[claims]]", f'id = "{cid}"']
    for key, value in (("kind", f'"{kind}"' if kind is not None else None),
                       ("scheme", f'"{scheme_key}"' if scheme_key is not None else None),
                       ("location", location), ("quote", quote), ("stated", stated)):
        if value is not None:
            lines.append(f"{key} = {value}")
    if extra:
        lines.append(extra)
    return "\n".join(lines) + "\n"


def paper(top="", paper_table=PAPER, schemes=None, claims=None):
    """A whole file: top-level keys, [paper], schemes, claims (defaults: one each)."""
    schemes = scheme() if schemes is None else schemes
    claims = claim() if claims is None else claims
    return top + paper_table + schemes + claims


def write(tmp_path, text, name="x.toml"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def error_of(tmp_path, text, name="x.toml", stage="load"):
    """The str() of the InputError raised by load_paper (stage 'load') or prepare ('prepare')."""
    path = write(tmp_path, text, name)
    if stage == "load":
        with pytest.raises(InputError) as info:
            load_paper(path)
    else:
        p = load_paper(path)          # must load cleanly: the error belongs to prepare
        with pytest.raises(InputError) as info:
            prepare(p)
    return str(info.value)


def where(file="x.toml", claim=None, scheme=None, field=None):
    """The prefix an InputError starts with, e.g. "x.toml: claim c1: field 'quote': "."""
    parts = [file]
    if claim is not None:
        parts.append(f"claim {claim}")
    if scheme is not None:
        parts.append(f"scheme {scheme}")
    if field is not None:
        parts.append(f"field '{field}'")
    return ": ".join(parts) + ": "


def assert_error(message, prefix, *fragments):
    assert message.startswith(prefix), message
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message, message


# ----------------------------------------------------------------------------- the valid base
def test_base_paper_is_valid(tmp_path):
    p = load_paper(write(tmp_path, paper()))
    assert p.id == "tiny" and [c.id for c in p.claims] == ["c1"]
    assert p.schemes["s"].mask == {-1: sympy.Rational(1, 2), 0: 1, 1: sympy.Rational(1, 2)}
    assert len(prepare(p)) == 1


# ----------------------------------------------------------------------------- the file
def test_malformed_toml(tmp_path):
    msg = error_of(tmp_path, PAPER + "[schemes.s\narity = 2\n")
    assert_error(msg, where(), "malformed TOML")


def test_non_utf8_file(tmp_path):
    msg = error_of(tmp_path, b'[paper]\nid = "caf\xe9"\n')
    assert_error(msg, where(), "not UTF-8")


def test_missing_paper_table(tmp_path):
    msg = error_of(tmp_path, paper(paper_table=""))
    assert_error(msg, where(field="paper"), "missing [paper]")


def test_unknown_top_level_field(tmp_path):
    msg = error_of(tmp_path, paper(top='colour = "blue"\n'))
    assert_error(msg, where(field="colour"), "unknown top-level field")


def test_unknown_field_in_paper_table(tmp_path):
    msg = error_of(tmp_path, paper(paper_table=PAPER + 'colour = "blue"\n'))
    assert_error(msg, where(field="paper.colour"), "unknown field")


def test_paper_missing_title(tmp_path):
    msg = error_of(tmp_path, paper(paper_table=PAPER.replace('title = "A tiny paper"\n', "")))
    assert_error(msg, where(field="paper.title"), "missing required field")


def test_claims_not_an_array(tmp_path):
    msg = error_of(tmp_path, paper(top="claims = 3\n", claims=""))
    assert_error(msg, where(field="claims"), "array of claim tables")


# ----------------------------------------------------------------------------- includes
def test_include_of_a_missing_file(tmp_path):
    msg = error_of(tmp_path, paper(top='include = ["catalogue/nowhere.toml"]\n'))
    assert_error(msg, where(field="include"), "nowhere.toml", "not found")


def test_include_of_itself_is_circular(tmp_path):
    msg = error_of(tmp_path, paper(top='include = ["x.toml"]\n'))
    assert_error(msg, where(field="include"), "circular include")


def test_circular_include_between_catalogues(tmp_path):
    write(tmp_path, 'include = ["b.toml"]\n' + scheme(key="pa"), "a.toml")
    write(tmp_path, 'include = ["a.toml"]\n' + scheme(key="pb"), "b.toml")
    msg = error_of(tmp_path, paper(top='include = ["a.toml"]\n'))
    assert_error(msg, where(file="b.toml", field="include"), "circular include", "a.toml")


def test_include_of_a_valid_catalogue(tmp_path):
    write(tmp_path, '[catalogue]\ntitle = "peers"\n' + scheme(key="peer"), "cat.toml")
    p = load_paper(write(tmp_path, paper(top='include = ["cat.toml"]\n')))
    assert set(p.schemes) == {"s", "peer"}


def test_error_inside_an_included_file_names_that_file(tmp_path):
    write(tmp_path, scheme(key="peer", arity="1"), "cat.toml")
    msg = error_of(tmp_path, paper(top='include = ["cat.toml"]\n'))
    assert_error(msg, where(file="cat.toml", scheme="peer", field="arity"), ">= 2")


# ----------------------------------------------------------------------------- claims
@pytest.mark.parametrize("text, field, fragment", [
    pytest.param(claim(extra="colour = 1"), "colour", "unknown field", id="unknown-field"),
    pytest.param(claim(quote=None), "quote", "missing required field", id="missing-quote"),
    pytest.param(claim(quote='"   "'), "quote", "must not be empty", id="empty-quote"),
    pytest.param(claim(location=None), "location", "missing required field", id="missing-location"),
    pytest.param(claim(stated=None), "stated", "missing required field", id="missing-stated"),
    pytest.param(claim(kind=None), "kind", "missing required field", id="missing-kind"),
    pytest.param(claim(stated="3"), "stated", "expected a table, got integer", id="stated-not-table"),
    pytest.param(claim(location="3"), "location", "expected a string, got integer",
                 id="integer-for-string"),
    pytest.param(claim().replace('kind = "mask"', "kind = 3"), "kind",
                 "expected a string, got integer", id="integer-kind"),
    pytest.param(claim(scheme_key="nowhere"), "scheme", "unknown scheme 'nowhere'",
                 id="unknown-scheme"),
    pytest.param(claim(extra='depends_on = ["nowhere"]'), "depends_on", "unknown claim 'nowhere'",
                 id="depends-on-unknown-claim"),
    pytest.param(claim(extra='depends_on = ["c1"]'), "depends_on", "cannot depend on itself",
                 id="depends-on-itself"),
    pytest.param(claim(extra='depends_on = "c0"'), "depends_on", "array of strings",
                 id="depends-on-not-array"),
    pytest.param(claim(extra='at = { a = "1/2" }'), "at.a", "unknown parameter 'a'",
                 id="at-on-scheme-without-parameters"),
])
def test_bad_claim_field(tmp_path, text, field, fragment):
    msg = error_of(tmp_path, paper(claims=text))
    assert_error(msg, where(claim="c1", field=field), fragment)


def test_duplicate_claim_id(tmp_path):
    msg = error_of(tmp_path, paper(claims=claim() + claim()))
    assert_error(msg, where(claim="c1", field="id"), "duplicate claim id")


def test_missing_claim_id(tmp_path):
    msg = error_of(tmp_path, paper(claims='\n[[claims]]\nkind = "mask"\n'))
    assert_error(msg, where(field="claims[0].id"), "missing or empty claim id")


def test_depends_on_a_later_claim_is_fine(tmp_path):
    text = paper(claims=claim(extra='depends_on = ["c2"]') + claim(cid="c2"))
    assert [c.depends_on for c in load_paper(write(tmp_path, text)).claims] == [("c2",), ()]


def test_unknown_claim_kind(tmp_path):
    msg = error_of(tmp_path, paper(claims=claim(kind="magic")), stage="prepare")
    assert_error(msg, where(claim="c1", field="kind"), "unknown kind 'magic'", "mask")


# ----------------------------------------------------------------------------- stated fields
@pytest.mark.parametrize("kind, stated, field, fragment", [
    pytest.param("mask", "{ lowest = -1 }", "stated.coefficients", "missing required field",
                 id="mask-without-coefficients"),
    pytest.param("smoothness", "{ maximal = true }", "stated.class", "missing required field",
                 id="smoothness-without-class"),
    pytest.param("support-size", "{}", "stated.size", "missing required field",
                 id="support-size-without-size"),
    pytest.param("uncheckable", "{}", "stated.reason", "missing required field",
                 id="uncheckable-without-reason"),
    pytest.param("mask", '{ coefficients = [1], colour = "red" }', "stated.colour", "unknown field",
                 id="unknown-stated-field"),
    pytest.param("smoothness", '{ class = "2" }', "stated.class", "expected an integer, got string",
                 id="string-for-integer"),
    pytest.param("smoothness", "{ class = true }", "stated.class", "expected an integer, got boolean",
                 id="boolean-for-integer"),
    pytest.param("smoothness", "{ class = 2, maximal = 1 }", "stated.maximal",
                 "expected true or false, got integer", id="integer-for-boolean"),
    pytest.param("smoothness", "{ class = -1 }", "stated.class", "must be >= 0", id="negative-class"),
    pytest.param("type", '{ type = "wobbly" }', "stated.type", "unknown value 'wobbly'",
                 id="value-not-among-choices"),
    pytest.param("mask", "{ coefficients = [0.5, 1, 0.5] }", "stated.coefficients[0]",
                 "a float where an exact value is needed", id="float-in-stated-list"),
    pytest.param("mask", "{ coefficients = [1, 2, 1], scale = 0.5 }", "stated.scale",
                 "a float where an exact value is needed", id="float-stated-scale"),
    pytest.param("support-size", "{ size = 5.5 }", "stated.size",
                 "a float where an exact value is needed", id="float-stated-value"),
    pytest.param("support-size", "{ size = true }", "stated.size", "got a boolean",
                 id="boolean-for-number"),
    pytest.param("support-size", '{ size = { approx = "about two" } }', "stated.size.approx",
                 "not a decimal number", id="approx-not-a-decimal"),
    pytest.param("support-size", '{ size = { approx = 5.5 } }', "stated.size.approx",
                 "expected a string, got float", id="approx-given-as-float"),
    pytest.param("support-size", '{ size = { approx = "5.5", digits = 2 } }', "stated.size.digits",
                 "unknown field", id="approx-with-unknown-field"),
    pytest.param("mask", '{ coefficients = ["1/0", 1, "1/2"] }', "stated.coefficients[0]",
                 "division by zero", id="division-by-zero-in-stated"),
    pytest.param("mask", '{ coefficients = ["half", 1, "1/2"] }', "stated.coefficients[0]",
                 "unknown name 'half'", id="unknown-name-in-stated"),
    pytest.param("mask", '{ coefficients = ["sqrt(2)", 1, "1/2"] }', "stated.coefficients[0]",
                 "rational", id="irrational-stated-coefficient"),
    pytest.param("mask", "{ coefficients = [] }", "stated.coefficients", "at least 1",
                 id="empty-stated-list"),
])
def test_bad_stated_field(tmp_path, kind, stated, field, fragment):
    msg = error_of(tmp_path, paper(claims=claim(kind=kind, stated=stated)), stage="prepare")
    assert_error(msg, where(claim="c1", field=field), fragment)


def test_printed_decimal_given_as_approx_is_accepted(tmp_path):
    text = paper(claims=claim(kind="support-size", stated='{ size = { approx = "5.5" } }'))
    [item] = prepare(load_paper(write(tmp_path, text)))
    size = item.stated.size
    assert isinstance(size, PrintedDecimal)
    assert (size.value, size.radius) == (sympy.Rational(11, 2), sympy.Rational(1, 20))


def test_printed_decimal_that_rounds_to_the_value_is_verified(tmp_path):
    # Ko-Lee-Yoon (2007), Table 1: ternary mask a_-6 .. a_5, so the support has
    # size (5 - (-6))/(3 - 1) = 11/2, printed as 5.5 in Table 2.
    ko = scheme(arity="3", lowest="-6",
                coefficients='"[-35, -81, -55, 231, 729, 1155, 1155, 729, 231, -55, -81, -35]/1296"')
    text = paper(schemes=ko, claims=claim(kind="support-size", stated='{ size = { approx = "5.5" } }'))
    [outcome] = audit(load_paper(write(tmp_path, text))).outcomes
    assert outcome.result.verdict.value == "verified"


# ----------------------------------------------------------------------------- schemes
@pytest.mark.parametrize("arity, fragment", [
    pytest.param("0", "arity must be >= 2, got 0", id="zero"),
    pytest.param("1", "arity must be >= 2, got 1", id="one"),
    pytest.param("-3", "arity must be >= 2, got -3", id="negative"),
    pytest.param("true", "expected an integer, got boolean", id="boolean"),
    pytest.param('"2"', "expected an integer, got string", id="string"),
    pytest.param("2.0", "expected an integer, got a float", id="float"),
])
def test_bad_arity(tmp_path, arity, fragment):
    msg = error_of(tmp_path, paper(schemes=scheme(arity=arity)))
    assert_error(msg, where(scheme="s", field="arity"), fragment)


def test_missing_arity(tmp_path):
    msg = error_of(tmp_path, paper(schemes=scheme().replace("arity = 2\n", "")))
    assert_error(msg, where(scheme="s", field="arity"), "missing required field")


@pytest.mark.parametrize("coefficients, field, fragment", [
    pytest.param("[0.5, 1, 0.5]", "mask.coefficients[0]", "a float where an exact value is needed",
                 id="float"),
    pytest.param('["1/2", true, "1/2"]', "mask.coefficients[1]", "got a boolean", id="boolean"),
    pytest.param('["1/2", "half", "1/2"]', "mask.coefficients[1]", "unknown name 'half'",
                 id="unknown-name"),
    pytest.param('["1/2", "z", "1/2"]', "mask.coefficients[1]", "unknown name 'z'",
                 id="z-in-a-coefficient"),
    pytest.param('["1/2", "gamma(1)", "1/2"]', "mask.coefficients[1]", "unknown function 'gamma'",
                 id="unknown-function"),
    pytest.param('["1/2", "__import__(\'os\')", "1/2"]', "mask.coefficients[1]",
                 "unknown function '__import__'", id="import-call"),
    pytest.param('["1/2", "a.__class__", "1/2"]', "mask.coefficients[1]",
                 "not allowed", id="attribute-access"),
    pytest.param('["1/2", "pi.real", "1/2"]', "mask.coefficients[1]",
                 "not allowed", id="attribute-of-a-known-name"),
    pytest.param('["1/2", "(lambda: 1)()", "1/2"]', "mask.coefficients[1]",
                 "only calls of named functions", id="lambda-call"),
    pytest.param('["1/2", "\'1\'", "1/2"]', "mask.coefficients[1]", "literal not allowed",
                 id="string-literal"),
    pytest.param('["1/2", "1/0", "1/2"]', "mask.coefficients[1]", "division by zero",
                 id="division-by-zero"),
    pytest.param('["1/2", "1/(2-2)", "1/2"]', "mask.coefficients[1]", "division by zero",
                 id="division-by-computed-zero"),
    pytest.param('["1/2", "0^(-1)", "1/2"]', "mask.coefficients[1]", "division by zero",
                 id="zero-to-negative-power"),
    pytest.param('["1/2", "1/", "1/2"]', "mask.coefficients[1]", "syntax error", id="syntax-error"),
    pytest.param('["1/2", "", "1/2"]', "mask.coefficients[1]", "empty expression",
                 id="empty-string"),
    pytest.param('["1/2", "2^100000", "1/2"]', "mask.coefficients[1]", "exceeds the limit",
                 id="huge-exponent"),
    pytest.param("[]", "mask.coefficients", "at least 1 value", id="empty-list"),
    pytest.param('"[]"', "mask.coefficients", "at least 1 value", id="empty-list-expression"),
    pytest.param("[0, 0, 0]", "mask", "empty or all zero", id="all-zero"),
    pytest.param('"[0, 0, 0]/4"', "mask", "empty or all zero", id="all-zero-list-expression"),
    pytest.param('"1/2"', "mask.coefficients", "expected a coefficient list", id="not-a-list"),
    pytest.param("3", "mask.coefficients", "expected an array", id="integer-for-list"),
])
def test_bad_mask_coefficients(tmp_path, coefficients, field, fragment):
    msg = error_of(tmp_path, paper(schemes=scheme(coefficients=coefficients)))
    assert_error(msg, where(scheme="s", field=field), fragment)


def test_mask_lowest_given_as_string(tmp_path):
    msg = error_of(tmp_path, paper(schemes=scheme(lowest='"-1"')))
    assert_error(msg, where(scheme="s", field="mask.lowest"), "expected an integer, got string")


def test_unknown_field_in_scheme(tmp_path):
    msg = error_of(tmp_path, paper(schemes=scheme(extra='colour = "red"')))
    assert_error(msg, where(scheme="s", field="colour"), "unknown field")


def test_scheme_without_a_definition(tmp_path):
    msg = error_of(tmp_path, paper(schemes="\n[schemes.s]\narity = 2\n"))
    assert_error(msg, where(scheme="s"), "exactly one of 'mask', 'symbol' or 'rules'")


def test_symbol_that_is_not_a_laurent_polynomial(tmp_path):
    msg = error_of(tmp_path, paper(schemes='\n[schemes.s]\narity = 2\nsymbol = "1/(1 + z)"\n'))
    assert_error(msg, where(scheme="s", field="symbol"), "not a Laurent polynomial")


def test_symbol_with_a_float(tmp_path):
    msg = error_of(tmp_path, paper(schemes='\n[schemes.s]\narity = 2\nsymbol = "0.5*(1 + z)^2/z"\n'))
    assert_error(msg, where(scheme="s", field="symbol"), "float literal")


def test_valid_rules_give_the_mask(tmp_path):
    hat = rules_scheme([(0, "[0]", "[1]"), (1, "[0, 1]", '["1/2", "1/2"]')])
    p = load_paper(write(tmp_path, paper(schemes=hat)))
    half = sympy.Rational(1, 2)
    assert p.schemes["s"].mask == {0: 1, 1: half, -1: half}


@pytest.mark.parametrize("rules, field, fragment", [
    pytest.param([(0, "[0]", "[1]")], "rules", "no rule for residue(s) [1]", id="missing-residue"),
    pytest.param([(0, "[0]", "[1]"), (1, "[0, 1]", '["1/2"]')], "rules[1].weights",
                 "1 weights for 2 offsets", id="fewer-weights-than-offsets"),
    pytest.param([(0, "[0]", "[1, 0]"), (1, "[0, 1]", '["1/2", "1/2"]')], "rules[0].weights",
                 "2 weights for 1 offsets", id="more-weights-than-offsets"),
    pytest.param([(0, "[0]", "[1]"), (0, "[0]", "[1]")], "rules[1].residue",
                 "given twice", id="residue-twice"),
    pytest.param([(0, "[0]", "[1]"), (2, "[0]", "[1]")], "rules[1].residue",
                 "must be in 0..1", id="residue-too-large"),
    pytest.param([(0, "[0, 0]", "[1, 1]"), (1, "[0]", "[1]")], "rules[0].offsets",
                 "distinct", id="repeated-offset"),
    pytest.param([(0, "[0.5]", "[1]"), (1, "[0]", "[1]")], "rules[0].offsets[0]",
                 "expected an integer", id="float-offset"),
    pytest.param([(0, "[0]", "[1.0]"), (1, "[0]", "[1]")], "rules[0].weights[0]",
                 "a float where an exact value is needed", id="float-weight"),
])
def test_bad_rules(tmp_path, rules, field, fragment):
    msg = error_of(tmp_path, paper(schemes=rules_scheme(rules)))
    assert_error(msg, where(scheme="s", field=field), fragment)


def test_rules_missing_residue_field(tmp_path):
    text = '\n[schemes.s]\narity = 2\n\n[[schemes.s.rules]]\noffsets = [0]\nweights = [1]\n'
    msg = error_of(tmp_path, paper(schemes=text))
    assert_error(msg, where(scheme="s", field="rules[0].residue"), "missing required field")


# ----------------------------------------------------------------------------- parameters and 'at'
PARAMETRIC = scheme(coefficients='["a", 1, "a"]', extra=PARAMETER_A)


def test_parametrised_scheme_with_a_value_in_its_domain(tmp_path):
    p = load_paper(write(tmp_path, paper(schemes=PARAMETRIC,
                                         claims=claim(extra='at = { a = "1/2" }'))))
    assert p.claims[0].at == {"a": sympy.Rational(1, 2)}
    assert len(prepare(p)) == 1


def test_parametrised_scheme_without_at(tmp_path):
    msg = error_of(tmp_path, paper(schemes=PARAMETRIC), stage="prepare")
    assert_error(msg, where(claim="c1", field="at"), "parameter(s) a", "give their values in 'at'")


@pytest.mark.parametrize("at, field, fragment", [
    pytest.param('{ a = 2 }', "at.a", "outside the parameter's domain", id="outside-domain"),
    pytest.param('{ a = "1" }', "at.a", "outside the parameter's domain", id="open-endpoint"),
    pytest.param('{ a = "-1/2" }', "at.a", "outside the parameter's domain", id="negative"),
    pytest.param('{ a = 0.5 }', "at.a", "a float where an exact value is needed", id="float"),
    pytest.param('{ a = true }', "at.a", "got a boolean", id="boolean"),
    pytest.param('{ a = "b" }', "at.a", "unknown name 'b'", id="unknown-name"),
    pytest.param('{ a = "1/0" }', "at.a", "division by zero", id="division-by-zero"),
    pytest.param('{ a = "sqrt(-1)" }', "at.a", "real number", id="complex"),
    pytest.param('{ a = "1/2", b = "1/2" }', "at.b", "unknown parameter 'b'", id="unknown-parameter"),
    pytest.param('3', "at", "expected a table", id="not-a-table"),
])
def test_bad_at(tmp_path, at, field, fragment):
    msg = error_of(tmp_path, paper(schemes=PARAMETRIC, claims=claim(extra=f"at = {at}")))
    assert_error(msg, where(claim="c1", field=field), fragment)


@pytest.mark.parametrize("domain, fragment", [
    pytest.param('"(1, 0)"', "empty interval", id="empty"),
    pytest.param('"0 to 1"', "expected an interval", id="not-an-interval"),
    pytest.param("[0, 1]", "expected an interval string", id="array"),
    pytest.param('"(0, 0.5)"', "float literal", id="float-bound"),
    pytest.param('"(0, sqrt(-1))"', "real numbers", id="complex-bound"),
])
def test_bad_parameter_domain(tmp_path, domain, fragment):
    bad = scheme(coefficients='["a", 1, "a"]', extra=f"[schemes.s.parameters.a]\ndomain = {domain}\n")
    msg = error_of(tmp_path, paper(schemes=bad))
    assert_error(msg, where(scheme="s", field="parameters.a.domain"), fragment)


def test_reserved_parameter_name(tmp_path):
    bad = scheme(extra="[schemes.s.parameters.pi]\n")
    msg = error_of(tmp_path, paper(schemes=bad))
    assert_error(msg, where(scheme="s", field="parameters.pi"), "not allowed")


# ----------------------------------------------------------------------------- added checks
def test_claimed_range_must_lie_inside_the_parameter_domain(tmp_path):
    text = paper(schemes=scheme(coefficients='["a", 1, "1 - a"]', extra=PARAMETER_A),
                 claims=claim(kind="smoothness", stated="{ class = 0 }",
                              extra='domain = { a = "(0, 2)" }'))
    assert_error(error_of(tmp_path, text), "x.toml: claim c1: field 'domain.a': ",
                 "not inside the parameter's domain")


def test_float_hint_mentions_approx_only_where_accepted(tmp_path):
    exact_only = error_of(tmp_path, paper(claims=claim(kind="submask-sums", stated="{ value = 1.0 }")),
                          stage="prepare")
    assert "approx" not in exact_only and "fraction" in exact_only
    printed = error_of(tmp_path, paper(claims=claim(kind="support-size", stated="{ size = 2.0 }")),
                       stage="prepare")
    assert "approx" in printed


def test_irrational_coefficient_is_reported_at_the_scheme(tmp_path):
    text = paper(schemes=scheme(coefficients='["sqrt(2)/4", 1, "1/2"]'))
    assert_error(error_of(tmp_path, text), "x.toml: scheme s: field 'mask': ", "not an exact rational")


def test_domain_bounds_may_contain_commas_inside_calls(tmp_path):
    text = paper(schemes=scheme(coefficients='["a", 1, "1 - a"]',
                                extra='[schemes.s.parameters.a]\ndomain = "(0, binomial(4, 2))"\n'),
                 claims=claim(stated=HAT_STATED, extra='at = { a = "1/2" }'))
    assert load_paper(write(tmp_path, text)).schemes["s"].parameters["a"].domain.upper == 6


def test_unknown_field_in_catalogue_table(tmp_path):
    write(tmp_path, '[catalogue]\ntitel = "typo"\n', "cat.toml")
    text = paper(top='include = ["cat.toml"]\n')
    assert_error(error_of(tmp_path, text), "cat.toml: field 'catalogue.titel': ", "unknown field")


def test_optimal_parameter_needs_the_other_parameters_fixed(tmp_path):
    extra = PARAMETER_A + '[schemes.s.parameters.b]\ndomain = "(0, 1)"\n'
    text = paper(schemes=scheme(coefficients='["a", 1, "1 - a + b - b"]', extra=extra),
                 claims=claim(kind="optimal-parameter", stated='{ parameter = "a", value = "1/2" }'))
    assert_error(error_of(tmp_path, text, stage="prepare"), "x.toml: claim c1: field 'at': ",
                 "fix the other parameter(s) b")


@pytest.mark.parametrize("schemes, prefix, fragment", [
    (scheme(arity="5000"), "x.toml: scheme s: field 'arity': ", "arity above 1000"),
    (rules_scheme([(0, "[0, 1000000]", '[1, 0]'), (1, "[0]", "[1]")]),
     "x.toml: scheme s: field 'rules[0].offsets': ", "beyond the limit"),
    ('\n[schemes.s]\narity = 2\nsymbol = "(1+z)^700*(1+z)^700"\n', "x.toml: scheme s: field 'symbol': ",
     "at most 1001 are supported"),
])
def test_resource_limits_on_schemes(tmp_path, schemes, prefix, fragment):
    assert_error(error_of(tmp_path, paper(schemes=schemes, claims="")), prefix, fragment)


@pytest.mark.parametrize("kind, stated, field", [
    ("norm", '{ difference = 1, sums = ["sqrt(2)"] }', "stated.sums[0]"),
    ("support", '{ lower = "pi", upper = 1 }', "stated.lower"),
    ("norm", '{ difference = 1, steps = 30 }', "stated.steps"),
])
def test_values_compared_with_rationals_must_be_rational(tmp_path, kind, stated, field):
    message = error_of(tmp_path, paper(claims=claim(kind=kind, stated=stated)), stage="prepare")
    assert message.startswith(f"x.toml: claim c1: field '{field}': "), message


# ----------------------------------------------------------------------------- non-stationary
def level_file(level="k", order=4, weight="T(alpha/(2*3^k), alpha/3^k)"):
    """A ternary level-dependent scheme t whose one weight w0 is a trigonometric B-spline T."""
    rules = [(residue, [0], ["w0"]) for residue in range(3)]
    return PAPER + level_scheme_toml("t", 3, rules, {"w0": weight}, "(0, pi/3)", level=level,
                                     functions={"T": {"kind": "trig-bspline", "order": order}})


def test_level_scheme_loads(tmp_path):
    paper = load_paper(write(tmp_path, level_file()))
    assert paper.schemes["t"].level is not None and "w0" in paper.schemes["t"].weights


@pytest.mark.parametrize("level", ["z", "alpha", "pi", "1k"])
def test_bad_level_name(tmp_path, level):
    assert "level" in error_of(tmp_path, level_file(level=level))


def test_trig_bspline_order_limit(tmp_path):
    assert "order" in error_of(tmp_path, level_file(order=40))


def test_trig_bspline_point_must_be_rational_multiple_of_mesh(tmp_path):
    message = error_of(tmp_path, level_file(weight="T(alpha^2, alpha/3^k)"))
    assert "rational multiple" in message


def test_stationary_kind_on_level_scheme_is_rejected(tmp_path):
    text = level_file() + claim_toml("smoothness", "{ class = 1 }", "t")
    assert "non-stationary" in error_of(tmp_path, text, stage="prepare")


# ----------------------------------------------------------------------------- the command line
# scheme_from_text reads `analyze --arity --mask [--lowest] [--parameter]` through the scheme
# table's own steps; its errors name the option.
def cli_error(*args, **kwargs):
    with pytest.raises(InputError) as info:
        scheme_from_text(*args, **kwargs)
    return str(info.value)


def test_command_line_list_is_centred_unless_lowest_is_given():
    s = scheme_from_text(2, "[1, 2, 1]/2")
    assert dict(s.mask) == {-1: sympy.Rational(1, 2), 0: 1, 1: sympy.Rational(1, 2)}
    assert s.arity == 2 and s.definition == "mask" and not s.parameters
    assert min(scheme_from_text(2, "[1, 2, 1]/2", lowest=0).mask) == 0


def test_command_line_polynomial_in_z_equals_the_list():
    s = scheme_from_text(2, "(1 + z)^2/(2*z)")
    assert s.definition == "symbol"
    assert s.mask == scheme_from_text(2, "[1, 2, 1]/2").mask
    assert s.laurent() == scheme_from_text(2, "[1, 2, 1]/2", lowest=-1).laurent()


def test_command_line_drops_zero_coefficients():
    assert dict(scheme_from_text(3, "[0, 1, 0]", lowest=-1).mask) == {0: 1}


def test_command_line_parameter():
    s = scheme_from_text(2, "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", lowest=-3, parameter="w")
    w = s.parameters["w"].symbol
    assert s.is_parametric and s.mask[-3] == -w and s.mask[-1] == sympy.Rational(1, 2) + w
    assert s.laurent({"w": sympy.Rational(1, 16)}).coeffs()[0] == sympy.Rational(-1, 16)
    poly = scheme_from_text(2, "(1 + z)^2/(2*z) + w*(z - 1)^2/z", parameter="w")
    assert poly.mask[1] == sympy.Rational(1, 2) + poly.parameters["w"].symbol


@pytest.mark.parametrize("args, kwargs, field, fragment", [
    pytest.param((1, "[1, 2, 1]/2"), {}, "--arity", "arity must be >= 2, got 1", id="arity-1"),
    pytest.param((0, "[1, 2, 1]/2"), {}, "--arity", "arity must be >= 2, got 0", id="arity-0"),
    pytest.param((5000, "[1, 1]"), {}, "--arity", "not supported", id="arity-huge"),
    pytest.param((2, "[0, 0, 0]"), {}, "--mask", "the mask is empty or all zero", id="all-zero"),
    pytest.param((2, "[]"), {}, "--mask", "the mask is empty or all zero", id="empty"),
    pytest.param((2, "[1, 2, 1]/0"), {}, "--mask", "division by zero", id="division-by-zero"),
    pytest.param((2, "[0.5, 1, 0.5]"), {}, "--mask", "float", id="float"),
    pytest.param((2, "__import__('os')"), {}, "--mask", "unknown function '__import__'", id="import-call"),
    pytest.param((2, "1/(1 + z)"), {}, "--mask", "not a Laurent polynomial", id="not-laurent"),
    pytest.param((2, "z^200000"), {}, "--mask", "exceeds the limit", id="power-beyond-limit"),
    pytest.param((2, "[1, z, 1]"), {}, "--mask", "unknown name 'z'", id="z-in-a-list"),
    pytest.param((2, "[1, w, 1]"), {}, "--mask", "unknown name 'w'", id="parameter-not-declared"),
    pytest.param((2, "[1, sqrt(2), 1]"), {}, "--mask", "coefficient of z^0 is not an exact rational: sqrt(2)",
                 id="irrational"),
    pytest.param((2, "(1 + z)^2/2"), {"lowest": -1}, "--lowest",
                 "--lowest applies to a coefficient list, not to a polynomial in z", id="lowest-with-polynomial"),
    pytest.param((2, "[1, 2, 1]"), {"lowest": 10**6}, "--lowest", "beyond the limit", id="lowest-beyond-limit"),
    pytest.param((2, "[w, 1, w]"), {"parameter": "pi"}, "--parameter", "'pi' cannot be a parameter name",
                 id="reserved-parameter"),
    pytest.param((2, "[w, 1, w]"), {"parameter": "z"}, "--parameter", "cannot be a parameter name", id="z"),
    pytest.param((2, "[w, 1, w]"), {"parameter": "2w"}, "--parameter", "cannot be a parameter name",
                 id="not-an-identifier"),
    pytest.param((2, "[1/w, 1, w]"), {"parameter": "w"}, "--mask", "coefficient of z^-1 is not a polynomial in w",
                 id="not-polynomial"),
    pytest.param((2, "[sqrt(2)*w, 1, w]"), {"parameter": "w"}, "--mask",
                 "coefficient of z^-1 is not a polynomial in w over Q", id="not-over-Q"),
])
def test_command_line_bad_input(args, kwargs, field, fragment):
    assert_error(cli_error(*args, **kwargs), where("command line", field=field), fragment)


def test_command_line_span_limit():
    assert_error(cli_error(2, "1 + z^1001"), where("command line", field="--mask"), "at most 1001")
    assert_error(cli_error(2, "[" + ", ".join(["1"] * 1002) + "]"), where("command line", field="--mask"),
                 "the mask spans 1002 indices")
