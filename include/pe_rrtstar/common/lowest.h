#pragma once
/// \file
/// The k lowest of a stream of values, kept in a small sorted array: the robust floors of
/// the map (FloorGrid) and of the support (SPlaneEstimator's ground bound) both rank
/// returns from the bottom, so that a few stray returns below the ground do not set them.

#include <cstddef>

namespace pe_rrtstar {

/// Offers `value` to lowest[0, k), the k lowest values offered so far in ascending order,
/// padded with +infinity until k have been offered: it enters in order if it is below the
/// k-th, which drops out. NaN never enters. \pre k >= 1.
template <class T>
void offerLowest(T* lowest, std::size_t k, T value) {
  if (!(value < lowest[k - 1])) return;
  std::size_t i = k - 1;
  for (; i > 0 && lowest[i - 1] > value; --i) lowest[i] = lowest[i - 1];
  lowest[i] = value;
}

}  // namespace pe_rrtstar
