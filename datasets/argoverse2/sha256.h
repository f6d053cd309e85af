// SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hexadecimal digits.
//
// Sha256Hex hashes a whole string at once. Sha256Hasher hashes a stream: the constructor starts
// a message, Update adds bytes (any split of the message gives the same digest), FinishHex pads,
// returns the digest and starts a new, empty message. Used to fingerprint canonical row dumps
// and uploads; a plain implementation, not constant time.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace trajbench::argoverse2 {

class Sha256Hasher {
 public:
  Sha256Hasher();

  void Update(std::string_view data);
  std::string FinishHex();

 private:
  void Reset();

  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> pending_;  // bytes of the block not yet compressed
  size_t pending_size_ = 0;
  uint64_t total_bytes_ = 0;
};

std::string Sha256Hex(std::string_view data);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_
