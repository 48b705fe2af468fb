import pytest
import sympy

from verify.core.expr import ExprError, Limits, parse_expr_safe, parse_list_safe, parse_printed_decimal

x = sympy.Symbol("x")


def test_rationals_are_exact():
    assert parse_expr_safe("1/1296") == sympy.Rational(1, 1296)


def test_caret_is_a_power_with_the_right_precedence():
    assert parse_expr_safe("-55/1296 + x^2", {"x": x}) == x ** 2 - sympy.Rational(55, 1296)


def test_pi_is_symbolic():
    assert parse_expr_safe("pi/3") == sympy.pi / 3


def test_coefficient_list_with_scale():
    assert parse_list_safe("[-1, 0, 9, 16, 9, 0, -1]/16")[2] == sympy.Rational(9, 16)


def test_whitelisted_function():
    assert parse_expr_safe("sqrt(4)") == 2
    # counterexamples of level claims are printed as 2N atan(t): they can be pasted back
    x = parse_expr_safe("2*atan(sqrt(2)/2)")
    assert x == 2 * sympy.atan(sympy.sqrt(2) / 2)
    assert sympy.expand_trig(sympy.cos(x)).simplify() == sympy.Rational(1, 3)


@pytest.mark.parametrize("text, message", [
    ("__import__('os').system('true')", "only calls of named functions"),
    ("__import__('os')", "unknown function"),
    ("x.__class__", "not allowed"),
    ("(lambda: 1)()", "only calls of named functions"),
    ("[i for i in range(3)]", "not allowed"),
    ("open('f')", "unknown function"),
    ("y + 1", "unknown name 'y'"),
    ("0.5", "float literal"),
    ("'text'", "literal not allowed"),
    ("1/0", "division by zero"),
    ("2**100000", "exceeds the limit"),
    ("1 < 2", "not allowed"),
    ("", "empty expression"),
    ("1 +", "syntax error"),
    ("sin(x=1)", "keyword arguments"),
    ("[1, 2]", "a list is not allowed"),
])
def test_rejected_expressions(text, message):
    with pytest.raises(ExprError, match=message):
        parse_expr_safe(text, {"x": x})


def test_deep_nesting_is_rejected():
    with pytest.raises(ExprError, match="nested"):
        parse_expr_safe("(" * 500 + "1" + ")" * 500)


def test_long_input_is_rejected():
    with pytest.raises(ExprError, match="longer than"):
        parse_expr_safe("1+" * 20000 + "1", limits=Limits(max_length=1000))


def test_huge_integer_literal_is_rejected():
    with pytest.raises(ExprError, match="digits"):
        parse_expr_safe("9" * 400)


def test_printed_decimal_rounding():
    d = parse_printed_decimal("5.5")
    assert d.contains(sympy.Rational(11, 2)) and d.contains(sympy.Rational(548, 100))
    assert not d.contains(sympy.Rational(556, 100))
    assert parse_printed_decimal("0.02").radius == sympy.Rational(1, 200)


def test_printed_decimal_rejects_words():
    with pytest.raises(ExprError):
        parse_printed_decimal("five")


@pytest.mark.parametrize("text", ["((1+x)^1000)^1000", "((2^1000)^1000)^1000", "binomial(2^1000, 3)"])
def test_nested_and_huge_powers_are_rejected(text):
    with pytest.raises(ExprError):
        parse_expr_safe(text, {"x": x})


def test_printed_decimal_with_a_huge_exponent_is_rejected():
    with pytest.raises(ExprError, match="too large an exponent"):
        parse_printed_decimal("1e999999999")


def test_as_sympy_takes_exact_numbers_and_never_a_string():
    from fractions import Fraction

    import flint

    from verify.core.expr import as_sympy
    assert as_sympy(flint.fmpq(3, 4)) == sympy.Rational(3, 4) and as_sympy(Fraction(1, 3)) == sympy.Rational(1, 3)
    assert as_sympy(5) == 5 and as_sympy(sympy.pi) is sympy.pi
    with pytest.raises(TypeError):
        as_sympy("__import__('os').system('true')")
