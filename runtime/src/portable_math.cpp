// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

// Each function reduces its argument exactly (or to within a rounding) to a short interval and
// sums a Taylor series there in Horner form. The constants are the doubles nearest to the
// mathematical values, or splits of them into a short head (whose products with small integers
// are exact) and a tail.

namespace libfloor::rt::portable {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// π/2 in three parts of 33, 33 and 53 bits: n · part is exact for |n| < 2^20.
constexpr double kPiOver2Part1 = 0x1.921fb54400000p+0;
constexpr double kPiOver2Part2 = 0x1.0b4611a600000p-34;
constexpr double kPiOver2Part3 = 0x1.3198a2e037073p-69;
// ln 2 in a 42-bit head (k · head exact for |k| < 2^11) and its tail.
constexpr double kLn2High = 0x1.62e42fefa3800p-1;
constexpr double kLn2Low = 0x1.ef35793c76730p-45;
constexpr double kPiHigh = 0x1.921fb54442d18p+1;
constexpr double kPiLow = 0x1.1a62633145c07p-53;
constexpr double kPiOver2High = 0x1.921fb54442d18p+0;
constexpr double kPiOver2Low = 0x1.1a62633145c07p-54;
constexpr double kPiOver4 = 0x1.921fb54442d18p-1;
constexpr double kThreePiOver4 = 0x1.2d97c7f3321d2p+1;
constexpr double kPiOver6High = 0x1.0c152382d7366p-1;
constexpr double kPiOver6Low = -0x1.ee6913347c2a6p-55;
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kTwoPi = 0x1.921fb54442d18p+2;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;
constexpr double kInvLn10 = 0x1.bcb7b1526e50ep-2;
constexpr double kSqrt3 = 0x1.bb67ae8584caap+0;
constexpr double kTanPiOver12 = 0x1.126145e9ecd56p-2;
constexpr double kSqrtHalf = 0x1.6a09e667f3bcdp-1;
// Beyond this, n · kPiOver2Part1 would no longer be exact: reduce modulo 2π first.
constexpr double kLargeAngle = 0x1p19 * kPiOver2High;
constexpr double kExpOverflow = 709.782712893384;    // ln(largest double)
constexpr double kExpUnderflow = -745.1332191019412;  // below ln(smallest subnormal / 2)

// The nearest integer to v (ties to even, the default rounding) for |v| < 2^51, without a call.
double nearestInteger(double v) noexcept {
    constexpr double kShift = 0x1.8p52;
    return (v + kShift) - kShift;
}

// The bits of a double and back (std::bit_cast is missing from Emscripten 3.1's libc++).
std::uint64_t bitsOf(double v) noexcept {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
}

double fromBits(std::uint64_t bits) noexcept {
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

// 2^k for a normal result, built from its bits.
double twoToThe(int k) noexcept { return fromBits(static_cast<std::uint64_t>(k + 1023) << 52); }

// Horner's scheme over coefficients c[0] + z (c[1] + z (c[2] + ...)).
template <std::size_t N>
double horner(double z, const double (&c)[N]) noexcept {
    double sum = c[N - 1];
    for (std::size_t i = N - 1; i-- > 0;) sum = c[i] + z * sum;
    return sum;
}

// sin r and cos r for |r| ≤ π/4 + a little: Taylor to r^17 and r^18 (next terms below 1e-19).
double sinKernel(double r) noexcept {
    static constexpr double c[] = {-1.0 / 6.0,          1.0 / 120.0,           -1.0 / 5040.0,
                                   1.0 / 362880.0,      -1.0 / 39916800.0,     1.0 / 6227020800.0,
                                   -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
    if (r == 0.0) return r;  // keeps the sign of -0
    const double z = r * r;
    return r + r * z * horner(z, c);
}

double cosKernel(double r) noexcept {
    static constexpr double c[] = {1.0 / 24.0,           -1.0 / 720.0,           1.0 / 40320.0,
                                   -1.0 / 3628800.0,     1.0 / 479001600.0,      -1.0 / 87178291200.0,
                                   1.0 / 20922789888000.0, -1.0 / 6402373705728000.0};
    const double z = r * r;
    const double half = 0.5 * z;
    const double w = 1.0 - half;
    // 1 - z/2 rounded, plus what that rounding lost, plus the higher terms.
    return w + (((1.0 - w) - half) + z * z * horner(z, c));
}

// x - n π/2 and n mod 4.
double reduceQuarterTurns(double x, int& quadrant) noexcept {
    if (std::abs(x) <= kPiOver4) {
        quadrant = 0;
        return x;
    }
    if (std::abs(x) > kLargeAngle) x = std::fmod(x, kTwoPi);
    const double n = nearestInteger(x * kTwoOverPi);
    quadrant = static_cast<int>(static_cast<long long>(n) & 3);
    return ((x - n * kPiOver2Part1) - n * kPiOver2Part2) - n * kPiOver2Part3;
}

// atan t for 0 ≤ t ≤ 1.
double atanUnit(double t) noexcept {
    // Below tan(π/12) the series converges fast; above, atan t = π/6 + atan((t√3 - 1)/(t + √3)).
    double head = 0.0, tail = 0.0, u = t;
    if (t > kTanPiOver12) {
        u = (t * kSqrt3 - 1.0) / (t + kSqrt3);
        head = kPiOver6High;
        tail = kPiOver6Low;
    }
    static constexpr double c[] = {-1.0 / 3.0,  1.0 / 5.0,  -1.0 / 7.0,  1.0 / 9.0,  -1.0 / 11.0, 1.0 / 13.0, -1.0 / 15.0,
                                   1.0 / 17.0,  -1.0 / 19.0, 1.0 / 21.0, -1.0 / 23.0, 1.0 / 25.0, -1.0 / 27.0};
    const double z = u * u;
    return head + ((u + u * z * horner(z, c)) + tail);
}

bool isInteger(double y) noexcept { return std::isfinite(y) && y == std::trunc(y); }
bool isOddInteger(double y) noexcept { return isInteger(y) && std::abs(std::fmod(y, 2.0)) == 1.0; }

// x^n for an integer x and an integer |n| ≤ 64 by squaring: exact while the powers fit in 53
// bits (10^22), where exp(n log x) would be a few units in the last place off.
double integerPower(double x, double y) noexcept {
    auto n = static_cast<long long>(std::abs(y));
    double result = 1.0, base = x;
    while (n > 0) {
        if (n & 1) result *= base;
        base *= base;
        n >>= 1;
    }
    return y < 0.0 ? 1.0 / result : result;
}

}  // namespace

double exp(double x) noexcept {
    if (std::isnan(x)) return x;
    if (x > kExpOverflow) return kInfinity;
    if (x < kExpUnderflow) return 0.0;
    const double k = nearestInteger(x * kInvLn2);
    const double r = (x - k * kLn2High) - k * kLn2Low;  // |r| ≤ ln2/2 + a rounding
    // e^r - 1 to r^13/13! (the next term is below 5e-18).
    static constexpr double c[] = {1.0 / 2.0,        1.0 / 6.0,          1.0 / 24.0,          1.0 / 120.0,
                                   1.0 / 720.0,      1.0 / 5040.0,       1.0 / 40320.0,       1.0 / 362880.0,
                                   1.0 / 3628800.0,  1.0 / 39916800.0,   1.0 / 479001600.0,   1.0 / 6227020800.0};
    const double expm1 = r + r * r * horner(r, c);
    const int e = static_cast<int>(k);
    if (e > -1022 && e < 1024) return (1.0 + expm1) * twoToThe(e);
    return std::ldexp(1.0 + expm1, e);  // a subnormal result rounds once, here
}

double log(double x) noexcept {
    if (std::isnan(x)) return x;
    if (x < 0.0) return kNaN;
    if (x == 0.0) return -kInfinity;
    if (std::isinf(x)) return x;
    int e = 0;
    double m = 0.0;  // [0.5, 1)
    const std::uint64_t bits = bitsOf(x);
    const int biased = static_cast<int>(bits >> 52);  // x > 0: no sign bit
    if (biased > 0 && biased < 2047) {
        e = biased - 1022;
        m = fromBits((bits & 0x000fffffffffffffull) | 0x3fe0000000000000ull);
    } else {
        m = std::frexp(x, &e);  // subnormal
    }
    if (m < kSqrtHalf) {
        m *= 2.0;
        --e;
    }
    // log(1 + f) = f - (f²/2 - s (f²/2 + R(s²))) with s = f / (2 + f): f is exact, so the
    // rounding errors sit in the small correction only.
    const double f = m - 1.0;
    const double s = f / (2.0 + f);
    const double z = s * s;
    static constexpr double c[] = {2.0 / 3.0,  2.0 / 5.0,  2.0 / 7.0,  2.0 / 9.0,  2.0 / 11.0,
                                   2.0 / 13.0, 2.0 / 15.0, 2.0 / 17.0, 2.0 / 19.0, 2.0 / 21.0};
    const double r = z * horner(z, c);
    const double halfSquare = 0.5 * f * f;
    const double k = static_cast<double>(e);
    return k * kLn2High + ((f - (halfSquare - s * (halfSquare + r))) + k * kLn2Low);
}

double log10(double x) noexcept {
    const double value = log(x) * kInvLn10;
    // An exact power of ten gives its exponent exactly, as tick spacings expect.
    const double k = std::isfinite(value) ? nearestInteger(value) : value;
    if (std::isfinite(value) && std::abs(value - k) < 1e-13 && std::abs(k) <= 22.0 && x == integerPower(10.0, k)) return k;
    return value;
}

double pow(double x, double y) noexcept {
    if (y == 0.0 || x == 1.0) return 1.0;
    if (std::isnan(x) || std::isnan(y)) return x + y;
    if (std::isinf(y)) {
        const double ax = std::abs(x);
        if (ax == 1.0) return 1.0;
        return (ax > 1.0) == (y > 0.0) ? kInfinity : 0.0;
    }
    const bool odd = isOddInteger(y);
    if (x == 0.0 || std::isinf(x)) {
        // ±0 and ±∞: the sign survives an odd integer power only.
        const bool large = (x != 0.0) == (y > 0.0);
        const double magnitude = large ? kInfinity : 0.0;
        return odd && std::signbit(x) ? -magnitude : magnitude;
    }
    if (x < 0.0 && !isInteger(y)) return kNaN;
    const double ax = std::abs(x);
    const double magnitude = std::abs(y) <= 64.0 && isInteger(y) && isInteger(ax) ? integerPower(ax, y) : exp(y * log(ax));
    return x < 0.0 && odd ? -magnitude : magnitude;
}

void sincos(double x, double& sine, double& cosine) noexcept {
    if (!std::isfinite(x)) {
        sine = cosine = kNaN;
        return;
    }
    int quadrant = 0;
    const double r = reduceQuarterTurns(x, quadrant);
    const double s = sinKernel(r), c = cosKernel(r);
    switch (quadrant) {
    case 0: sine = s; cosine = c; break;
    case 1: sine = c; cosine = -s; break;
    case 2: sine = -s; cosine = -c; break;
    default: sine = -c; cosine = s; break;
    }
}

double sin(double x) noexcept {
    if (!std::isfinite(x)) return kNaN;
    int quadrant = 0;
    const double r = reduceQuarterTurns(x, quadrant);
    switch (quadrant) {
    case 0: return sinKernel(r);
    case 1: return cosKernel(r);
    case 2: return -sinKernel(r);
    default: return -cosKernel(r);
    }
}

double cos(double x) noexcept {
    if (!std::isfinite(x)) return kNaN;
    int quadrant = 0;
    const double r = reduceQuarterTurns(x, quadrant);
    switch (quadrant) {
    case 0: return cosKernel(r);
    case 1: return -sinKernel(r);
    case 2: return -cosKernel(r);
    default: return sinKernel(r);
    }
}

double atan(double x) noexcept {
    if (std::isnan(x)) return x;
    const double t = std::abs(x);
    const double a = t > 1.0 ? (kPiOver2High - atanUnit(1.0 / t)) + kPiOver2Low : atanUnit(t);
    return std::copysign(a, x);
}

double atan2(double y, double x) noexcept {
    if (std::isnan(x) || std::isnan(y)) return x + y;
    if (y == 0.0) return std::signbit(x) ? std::copysign(kPiHigh, y) : y;
    if (x == 0.0) return std::copysign(kPiOver2High, y);
    if (std::isinf(x)) {
        if (std::isinf(y)) return std::copysign(x > 0.0 ? kPiOver4 : kThreePiOver4, y);
        return x > 0.0 ? std::copysign(0.0, y) : std::copysign(kPiHigh, y);
    }
    if (std::isinf(y)) return std::copysign(kPiOver2High, y);
    const double ax = std::abs(x), ay = std::abs(y);
    double a = ay > ax ? (kPiOver2High - atanUnit(ax / ay)) + kPiOver2Low : atanUnit(ay / ax);
    if (x < 0.0) a = (kPiHigh - a) + kPiLow;
    return std::copysign(a, y);
}

double asin(double x) noexcept {
    if (std::isnan(x)) return x;
    if (std::abs(x) > 1.0) return kNaN;
    return atan2(x, std::sqrt((1.0 - x) * (1.0 + x)));
}

double acos(double x) noexcept {
    if (std::isnan(x)) return x;
    if (std::abs(x) > 1.0) return kNaN;
    return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

double hypot(double x, double y) noexcept {
    double a = std::abs(x), b = std::abs(y);
    if (std::isinf(a) || std::isinf(b)) return kInfinity;
    if (std::isnan(a) || std::isnan(b)) return kNaN;
    if (a < b) std::swap(a, b);
    if (a == 0.0) return 0.0;
    // Scale by a power of two (exact) where a² would overflow or both squares underflow.
    double scale = 1.0;
    if (a > 0x1p500) {
        a *= 0x1p-600;
        b *= 0x1p-600;
        scale = 0x1p600;
    } else if (a < 0x1p-500) {
        a *= 0x1p600;
        b *= 0x1p600;
        scale = 0x1p-600;
    }
    return std::sqrt(a * a + b * b) * scale;
}

}  // namespace libfloor::rt::portable
