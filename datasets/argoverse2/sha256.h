// SHA-256 (FIPS 180-4) of a byte string, as 64 lower-case hexadecimal digits.
//
// Used to fingerprint canonical row dumps; a plain one-shot implementation, not constant time.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_

#include <string>
#include <string_view>

namespace trajbench::argoverse2 {

std::string Sha256Hex(std::string_view data);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_SHA256_H_
