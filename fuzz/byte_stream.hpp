#pragma once
// The fuzz targets' input read as a stream of bytes (0 past its end), and the values
// they draw from it.
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace stance::fuzz {

struct ByteStream {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  double unit() { return (byte() * 256.0 + byte()) / 65535.0; }          // [0, 1]
  double signedUnit() { return 2.0 * unit() - 1.0; }                    // [-1, 1]
  double scale() { return std::pow(10.0, -9.0 + 15.0 * unit()); }        // 1e-9 .. 1e6
  double moderate() { return (static_cast<int>(byte()) - 128) / 32.0; }  // multiples of 1/32 in [-4, 4)
};

}  // namespace stance::fuzz
