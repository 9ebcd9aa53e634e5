#pragma once
// a b for finite complex values, as std::complex's product gives them, without its NaN test
// (C99 Annex G's recovery of infinities, a call to __muldc3 / __mulsc3 per product), which no
// coefficient, phasor or spectrum of the simulator needs.

#include <complex>

namespace millimap {

template <typename T>
std::complex<T> Times(std::complex<T> a, std::complex<T> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

}  // namespace millimap
