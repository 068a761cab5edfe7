"""The exponential, written out so that compiled loops over lanes vectorise.

libm's ``exp`` is an opaque call: the compiler cannot vectorise a loop that
makes it, and the right-hand side (eq. 13) needs one per evaluation. This one
is plain arithmetic: Cody-Waite reduction ``x = k ln 2 + r`` with
``|r| <= ln 2 / 2``, a degree-13 Taylor polynomial for ``e^r`` (truncation
below 1e-17), and ``2^k`` put together from its bits; every branch is a
select. It agrees with libm to 1 ulp. In Python ``2^k`` comes from
``math.ldexp``; in compiled code ``core._jit`` supplies a bit cast.
"""

import math

LOG2E = 1.4426950408889634  # 1 / ln 2
# ln 2 in two parts (fdlibm): k LN2_HI is exact for |k| < 2^11.
LN2_HI = 6.93147180369123816490e-01
LN2_LO = 1.90821492927058770002e-10
OVERFLOW = 709.782712893384  # above: e^x > the largest double
UNDERFLOW = -745.1332191019412  # below: e^x < half the smallest subnormal
# Taylor coefficients 1/n!, written out so that compiled code keeps them constant.
T2, T3, T4, T5, T6, T7 = (1.0 / math.factorial(n) for n in range(2, 8))
T8, T9, T10, T11, T12, T13 = (1.0 / math.factorial(n) for n in range(8, 14))


def power_of_two(k):
    """``2^k`` [-] for an integer ``-1022 <= k <= 1023``."""
    return math.ldexp(1.0, k)


def exp(x):
    """``e^x`` [-] to within 1 ulp of libm; inf above OVERFLOW, 0 below UNDERFLOW, NaN kept."""
    safe = x if x == x else 0.0  # NaN: compute on 0, return x at the end
    clamped = min(max(safe, -746.0), 710.0)
    k = math.floor(clamped * LOG2E + 0.5)
    r = (clamped - k * LN2_HI) - k * LN2_LO
    poly = T13 * r + T12
    poly = poly * r + T11
    poly = poly * r + T10
    poly = poly * r + T9
    poly = poly * r + T8
    poly = poly * r + T7
    poly = poly * r + T6
    poly = poly * r + T5
    poly = poly * r + T4
    poly = poly * r + T3
    poly = poly * r + T2
    poly = poly * r + 1.0
    poly = poly * r + 1.0
    # 2^k as two factors, so that each stays a normal number down to 2^-1075.
    half = k >> 1
    value = poly * power_of_two(half) * power_of_two(k - half)
    value = math.inf if x > OVERFLOW else value
    value = 0.0 if x < UNDERFLOW else value
    return value if x == x else x
