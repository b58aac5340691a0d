// SPDX-License-Identifier: Apache-2.0
#pragma once

// Elementary functions that give the same bits on every platform.
//
// The C library's exp, log, sin, cos, atan2, ... differ between glibc on x86-64, glibc on 32-bit
// x86, musl (WebAssembly) and the phones' libraries in their last bits, and a particle filter turns
// one differing bit into a different cloud a few updates later. These are built only from IEEE-754
// additions, multiplications, divisions and square roots (plus exact operations such as frexp,
// ldexp and fmod), so on any IEEE-754 machine that rounds each double operation once (no x87
// excess precision: `-mfpmath=sse` on 32-bit x86; no fused multiply-add: `-ffp-contract=off`)
// the same input gives the same output. They are accurate to about 2 units in the last place;
// they are not correctly rounded, and do not need to be.
//
// sin and cos reduce arguments beyond 2^19 · π/2 modulo the double nearest 2π first: exact,
// but not the mathematical reduction, so far out there they lose accuracy (never range or
// determinism). Nothing in the runtime takes angles that large except from corrupt input.

namespace libfloor::rt::portable {

double exp(double x) noexcept;
double log(double x) noexcept;
double log10(double x) noexcept;
// x^y for the cases of C's pow (signs, zeros, infinities, NaN); exp(y log x) inside, so the
// relative error grows with |y log x|.
double pow(double x, double y) noexcept;
double sin(double x) noexcept;
double cos(double x) noexcept;
void sincos(double x, double& sine, double& cosine) noexcept;
double atan(double x) noexcept;
double atan2(double y, double x) noexcept;
double asin(double x) noexcept;
double acos(double x) noexcept;
// sqrt(x² + y²) without overflow or underflow on the way.
double hypot(double x, double y) noexcept;

}  // namespace libfloor::rt::portable
